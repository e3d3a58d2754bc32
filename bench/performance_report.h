#pragma once
// The Performance section of quartet-bench's report.md, from performance.csv's rows: rays per
// second against a raw Embree loop, light sub-paths per second per method, scaling over thread
// counts, and peak memory against resolution.
#include <string>
#include <vector>

#include "bench/performance_results.h"

namespace quartet {

// The 4K memory budget: fourchain renders 3840×2160 within 3 GB peak RSS (the bench's
// memory section runs it unless told not to).
inline constexpr int kMemoryBudgetWidth = 3840, kMemoryBudgetHeight = 2160;
inline constexpr double kMemoryBudgetBytes = 3e9;

// What the reader needs to judge the figures on a shared machine.
struct PerformanceContext {
  int hardwareThreads = 0;
  std::string loadAverage;  // /proc/loadavg's 1, 5 and 15 minute figures at the start, or empty
  double budgetSeconds = 0.0, elapsedSeconds = 0.0;
  int rayBounces = 0;
};

// Markdown from "## Performance" on; a subsection is left out when no row of its kind exists.
// Ratios are between rows of the same scene (and thread count), which were measured interleaved.
std::string formatPerformanceReport(const std::vector<PerformanceRow>& rows,
                                    const PerformanceContext& context);

}  // namespace quartet

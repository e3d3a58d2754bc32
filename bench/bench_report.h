#pragma once
// quartet-bench's summary: error at equal time (the last checkpoint) per scene and method, and
// the speed-up over uniform SPPM — the time SPPM needs to reach a method's final error, read off
// SPPM's error-versus-time curve by linear interpolation in log–log space, over the method's time.
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_results.h"

namespace quartet {

// A curve sampled at ascending times: the first time it reaches `target` (relMSE), interpolated
// linearly between checkpoints in (log t, log e). Empty when the curve never gets that low.
std::optional<double> timeToReachError(const std::vector<double>& seconds,
                                       const std::vector<double>& errors, double target);

// Markdown: one table per scene, a row per method with the mean (over seeds) relMSE, RMSE and
// MAPE at the last checkpoint and the speed-up over `baseline` (when that method was run).
std::string formatBenchReport(const std::vector<BenchRow>& rows,
                              const std::string& baseline = "sppm");

}  // namespace quartet

#pragma once
// One row of quartet-bench's results.csv per scene, method, seed and checkpoint, and the CSV
// text (RFC 4180: fields holding a comma, quote or line break are quoted, quotes doubled).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "metrics/error_metrics.h"

namespace quartet {

struct BenchRow {
  std::string scene;
  std::string method;
  uint64_t seed = 0;
  int checkpoint = 0;    // index into the schedule, from 0
  double seconds = 0.0;  // render (wall) time at the iteration boundary where the image was taken
  double cpuSeconds =
      0.0;  // process CPU time over the same steps (shared cores: deps.md pitfall 9)
  uint64_t iterations = 0;
  uint64_t lightPaths = 0;
  ErrorMetrics whole;
  std::optional<ErrorMetrics> hard;  // over the scene's hard-pixel mask, when it has one
  // The photon term against the reference's indirect part (bench_reference.h), when both exist.
  std::optional<ErrorMetrics> indirect;
};

std::string csvEscape(std::string_view field);

// The header line, then one line per row; the mask columns are empty for a scene without one.
std::string formatResultsCsv(const std::vector<BenchRow>& rows);
extern const char* const kResultsCsvHeader;

}  // namespace quartet

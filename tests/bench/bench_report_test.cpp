// quartet-bench's summary (bench/bench_report.h): the time to reach an error, the speed-up over
// uniform SPPM and the median over seeds, on rows small enough to work out by hand. The metrics
// themselves are tested in tests/metrics/error_metrics_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/bench_report.h"

namespace quartet {
namespace {

TEST(BenchReport, TimeToReachInterpolatesLogLog) {
  // relMSE ∝ 1/t: 1 at 1 s, 0.25 at 4 s; 0.5 lies halfway in log e, so at 2 s.
  const std::vector<double> t{1.0, 4.0}, e{1.0, 0.25};
  EXPECT_NEAR(*timeToReachError(t, e, 0.5), 2.0, 1e-12);
  EXPECT_EQ(*timeToReachError(t, e, 2.0), 1.0);
  EXPECT_FALSE(timeToReachError(t, e, 0.1).has_value());
}

TEST(BenchReport, SpeedUpOverSppm) {
  // sppm: relMSE 1/t over 1..8 s. fast reaches 0.125 at 2 s, which sppm reaches at 8 s: 4×.
  std::vector<BenchRow> rows;
  for (int k = 0; k < 4; ++k) {
    BenchRow r{"s", "sppm", 1, k, std::exp2(k), 0.0, 0, 0, {}, {}, {}};
    r.whole.relMse = 1.0 / r.seconds;
    rows.push_back(r);
  }
  BenchRow fast{"s", "fast", 1, 0, 2.0, 0.0, 0, 0, {}, {}, {}};
  fast.whole.relMse = 0.125;
  rows.push_back(fast);
  const std::string md = formatBenchReport(rows);
  EXPECT_NE(md.find("| fast | 2 | 0.125 |"), std::string::npos) << md;
  EXPECT_NE(md.find("4×"), std::string::npos) << md;
  // Columns: seconds, relMSE, relMSE ε=1e-3, MAPE, the five quintiles, speed-up, time to reach.
  EXPECT_NE(md.find("| sppm | 8 | 0.125 | 0 | 0 | 0 | 0 | 0 | 0 | 0 | 1× (baseline) | 8 |"),
            std::string::npos)
      << md;
  // Time to reach sppm's final error (0.125): fast is there at its only checkpoint, 2 s.
  EXPECT_NE(md.find("| fast | 2 | 0.125 | 0 | 0 | 0 | 0 | 0 | 0 | 0 | 4× | 2 |"), std::string::npos)
      << md;
}

TEST(BenchReport, MedianAndRangeOverSeeds) {
  // Three seeds at one checkpoint: relMSE 0.1, 0.5, 0.2 → median 0.2, range 0.1–0.5 (a mean,
  // 0.267, would follow the outlier).
  std::vector<BenchRow> rows;
  const double errors[3] = {0.1, 0.5, 0.2};
  for (int seed = 1; seed <= 3; ++seed) {
    BenchRow r{"s", "sppm", uint64_t(seed), 0, 1.0, 0.0, 0, 0, {}, {}, {}};
    r.whole.relMse = errors[seed - 1];
    rows.push_back(r);
  }
  const std::string md = formatBenchReport(rows);
  EXPECT_NE(md.find("| sppm | 1 | 0.2 [0.1–0.5] |"), std::string::npos) << md;
}

}  // namespace
}  // namespace quartet

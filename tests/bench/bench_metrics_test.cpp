// The metrics the bench reports (method.md §8), on images small enough to work out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/bench_report.h"
#include "metrics/error_metrics.h"

namespace quartet {
namespace {

TEST(BenchMetrics, RelMseRmseMapeByHand) {
  // Two pixels. Pixel 0: ref 1, image 2 in every channel → d² / (1 + 0.01) = 1 / 1.01.
  // Pixel 1: ref 0, image 0.1 → 0.01 / (0 + 0.01) = 1. Mean over 6 channel values.
  const std::vector<float> ref{1, 1, 1, 0, 0, 0};
  const std::vector<float> img{2, 2, 2, 0.1f, 0.1f, 0.1f};
  const ErrorMetrics m = computeErrorMetrics(img, ref);
  const double d1 = double(0.1f);
  EXPECT_NEAR(m.relMse, (3.0 / 1.01 + 3.0 * d1 * d1 / 0.01) / 6.0, 1e-7);
  EXPECT_NEAR(m.rmse, std::sqrt((3.0 + 3.0 * d1 * d1) / 6.0), 1e-7);
  EXPECT_NEAR(m.mape, (3.0 / 1.01 + 3.0 * d1 / 0.01) / 6.0, 1e-6);
  EXPECT_EQ(m.pixels, 2u);
}

TEST(BenchMetrics, MaskSelectsHardPixels) {
  const std::vector<float> ref{1, 1, 1, 0, 0, 0};
  const std::vector<float> img{2, 2, 2, 0, 0, 0};
  const std::vector<unsigned char> hardFirst{1, 0};
  const ErrorMetrics m = computeErrorMetrics(img, ref, hardFirst);
  EXPECT_EQ(m.pixels, 1u);
  EXPECT_NEAR(m.relMse, 1.0 / 1.01, 1e-9);
  EXPECT_NEAR(m.rmse, 1.0, 1e-9);
}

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
    BenchRow r{"s", "sppm", 1, k, std::exp2(k), 0.0, 0, 0, {}, {}};
    r.whole.relMse = 1.0 / r.seconds;
    rows.push_back(r);
  }
  BenchRow fast{"s", "fast", 1, 0, 2.0, 0.0, 0, 0, {}, {}};
  fast.whole.relMse = 0.125;
  rows.push_back(fast);
  const std::string md = formatBenchReport(rows);
  EXPECT_NE(md.find("| fast | 2 | 0.125 |"), std::string::npos) << md;
  EXPECT_NE(md.find("4×"), std::string::npos) << md;
  EXPECT_NE(md.find("| sppm | 8 | 0.125 | 0 | 0 | 1× (baseline) | 8 |"), std::string::npos) << md;
  // Time to reach sppm's final error (0.125): fast is there at its only checkpoint, 2 s.
  EXPECT_NE(md.find("| fast | 2 | 0.125 | 0 | 0 | 4× | 2 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace quartet

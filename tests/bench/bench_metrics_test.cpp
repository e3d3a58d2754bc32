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
  EXPECT_NEAR(m.relMseFine, (3.0 / 1.001 + 3.0 * d1 * d1 / 0.001) / 6.0, 1e-6);
  EXPECT_EQ(m.pixels, 2u);
}

TEST(BenchMetrics, QuintilesOrderPixelsByReferenceLuminance) {
  // Ten grey pixels, reference luminance 0.1..1.0 (shuffled); only the two darkest are wrong,
  // by 0.1 each: the darkest fifth holds all the error, the others none.
  std::vector<float> ref, img;
  const int order[10] = {7, 2, 9, 0, 5, 1, 8, 3, 6, 4};
  for (int k : order) {
    const float r = 0.1f * float(k + 1);
    for (int c = 0; c < 3; ++c) ref.push_back(r), img.push_back(k < 2 ? r + 0.1f : r);
  }
  const ErrorMetrics m = computeErrorMetrics(img, ref);
  const double r1 = double(0.1f), r2 = double(0.2f), d = double(0.1f);
  EXPECT_NEAR(m.relMseByQuintile[0], (d * d / (r1 * r1 + 0.01) + d * d / (r2 * r2 + 0.01)) / 2.0,
              1e-5);
  for (int q = 1; q < 5; ++q) EXPECT_EQ(m.relMseByQuintile[q], 0.0) << q;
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

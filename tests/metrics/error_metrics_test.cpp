// The error metrics the bench reports (metrics/error_metrics.h, method.md §8), on images small
// enough to work out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

}  // namespace
}  // namespace quartet

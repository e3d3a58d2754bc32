// The RNG and the warps (sampling/rng.h, sampling/warp.h): a stream is the published PCG32 and
// repeats exactly, streams and seeds differ; every warp's samples are distributed by the density
// it reports, checked as E[g/p] = ∫ g over its domain on a midpoint grid of [0,1)².
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>

#include "sampling/rng.h"
#include "sampling/warp.h"

namespace quartet {
namespace {

TEST(Rng, IsPcg32AndAStreamRepeatsWhileOtherStreamsAndSeedsDiffer) {
  // pcg32_srandom_r(42, 54) in O'Neill's pcg-c-basic demo.
  Rng reference(54, 42);
  for (uint32_t expected : {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u, 0x83d2f293u, 0xbfa4784bu})
    EXPECT_EQ(reference.nextU32(), expected);

  const uint64_t stream = hashIndices(7, 1, 2);
  Rng a(stream, 9), b(stream, 9), otherStream(hashIndices(7, 1, 3), 9), otherSeed(stream, 10);
  int sameStream = 0, sameSeed = 0;
  for (int i = 0; i < 1000; ++i) {
    const uint32_t x = a.nextU32();
    ASSERT_EQ(x, b.nextU32()) << i;
    sameStream += x == otherStream.nextU32();
    sameSeed += x == otherSeed.nextU32();
  }
  EXPECT_LE(sameStream, 1);
  EXPECT_LE(sameSeed, 1);
  b.reset(stream, 9);
  a.reset(stream, 9);
  EXPECT_EQ(a.nextU32(), b.nextU32());
}

TEST(Rng, UniformIsInTheUnitIntervalWithMeanOneHalf) {
  Rng rng(3);
  constexpr int n = 100000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const float u = rng.uniform();
    ASSERT_GE(u, 0.f);
    ASSERT_LT(u, 1.f);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 4 * std::sqrt(1.0 / 12.0 / n));
}

// E[g(x)/p(x)] over a 256² midpoint grid of u, for x = warp(u) and p its reported density.
double gridEstimate(const std::function<double(vec2)>& gOverPdf) {
  constexpr int n = 256;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) sum += gOverPdf(vec2((i + 0.5f) / n, (j + 0.5f) / n));
  return sum / (n * n);
}

double g(vec3 w) {
  return 1.0 + w.x + double(w.y) * w.y + w.z;
}

TEST(Warp, SamplesFollowTheDensityEachWarpReports) {
  const double pi = 3.14159265358979323846;
  // Uniform sphere: ∫ (1 + x + y² + z) dω = 4π + 4π/3.
  EXPECT_NEAR(gridEstimate([](vec2 u) { return g(sampleUniformSphere(u)) / uniformSpherePdf(); }),
              16 * pi / 3, 1e-3 * 16 * pi / 3);
  // Cosine hemisphere, g·cos θ: ∫ cos θ (1 + x + y² + z) dω = π + π/4 + 2π/3.
  EXPECT_NEAR(gridEstimate([](vec2 u) {
                const vec3 w = sampleCosineHemisphere(u);
                return g(w) * w.z / cosineHemispherePdf(w.z);
              }),
              23 * pi / 12, 1e-3 * 23 * pi / 12);
  // Cone of cos θ ≥ 1/2: 2π(1 − c) + π((1 − c) − (1 − c³)/3) + π(1 − c²) = 47π/24.
  EXPECT_NEAR(gridEstimate([](vec2 u) {
                const vec3 w = sampleUniformCone(u, 0.5f);
                EXPECT_GE(w.z, 0.5f - 1e-6f);
                return g(w) / uniformConePdf(0.5f);
              }),
              47 * pi / 24, 1e-3 * 47 * pi / 24);
  // Unit disc, density 1/π: ∫ (1 + x + y²) dA = π + π/4.
  EXPECT_NEAR(gridEstimate([pi](vec2 u) {
                const vec2 d = sampleConcentricDisk(u);
                EXPECT_LE(d.x * d.x + d.y * d.y, 1.f + 1e-6f);
                return g(vec3(d, 0.f)) * pi;
              }),
              5 * pi / 4, 1e-3 * 5 * pi / 4);
  // Barycentrics uniform over the triangle b0, b1 ≥ 0, b0 + b1 ≤ 1 (area 1/2, density 2):
  // ∫ (1 + b0 + b1²) = 1/2 + 1/6 + 1/12.
  EXPECT_NEAR(gridEstimate([](vec2 u) {
                const vec2 b = sampleUniformTriangle(u);
                EXPECT_TRUE(b.x >= 0.f && b.y >= 0.f && b.x + b.y <= 1.f + 1e-6f);
                return (1.0 + b.x + double(b.y) * b.y) / 2.0;
              }),
              0.75, 1e-3 * 0.75);
}

}  // namespace
}  // namespace quartet

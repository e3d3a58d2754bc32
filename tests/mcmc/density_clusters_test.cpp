// D_uni clusters: the estimate is ΣΨ/ΣA per cluster, leaves split only once two random halves
// of their samples agree, and regions without data fall back as method.md §3.1 says.
#include <gtest/gtest.h>

#include <vector>

#include "mcmc/density_clusters.h"

namespace quartet {
namespace {

TEST(DensityClusters, UniformDensityIsRecoveredEverywhere) {
  const int w = 16, h = 16;
  DensityClusters::Settings settings;
  settings.minSamples = 100;
  DensityClusters clusters(w, h, settings);
  std::vector<double> psi(w * h, 0.3);
  std::vector<float> area(w * h, 2.f);
  Rng rng(1);
  for (int i = 0; i < 10; ++i) clusters.accumulate(psi, area, rng);
  std::vector<float> d(w * h);
  float dMax = 0;
  ASSERT_TRUE(clusters.densities(d, &dMax));
  for (float v : d) EXPECT_NEAR(v, 0.15f, 1e-6f);
  EXPECT_NEAR(dMax, 0.15f, 1e-6f);
  EXPECT_GT(clusters.leafCount(), 1u);  // agreeing halves and enough samples: the tree refines
}

TEST(DensityClusters, RefinementSeparatesADenseHalfFromASparseOne) {
  const int w = 32, h = 32;
  DensityClusters::Settings settings;
  settings.minSamples = 50;
  DensityClusters clusters(w, h, settings);
  std::vector<double> psi(w * h);
  std::vector<float> area(w * h, 1.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) psi[y * w + x] = x < w / 2 ? 4.0 : 1.0;
  Rng rng(2);
  for (int i = 0; i < 40; ++i) clusters.accumulate(psi, area, rng);
  std::vector<float> d(w * h);
  float dMax = 0;
  ASSERT_TRUE(clusters.densities(d, &dMax));
  EXPECT_NEAR(d[5 * w + 2], 4.f, 0.2f);
  EXPECT_NEAR(d[5 * w + w - 3], 1.f, 0.2f);
  EXPECT_NEAR(dMax, 4.f, 0.2f);
}

TEST(DensityClusters, NoDataMeansNoEstimateAndZeroDensityIsKept) {
  const int w = 8, h = 8;
  DensityClusters clusters(w, h);
  std::vector<float> d(w * h);
  float dMax = -1;
  EXPECT_FALSE(clusters.densities(d, &dMax));  // nothing accumulated yet: the caller uses σ_D = 1
  std::vector<double> psi(w * h, 0.0);
  std::vector<float> area(w * h, 1.f);
  Rng rng(3);
  clusters.accumulate(psi, area, rng);
  EXPECT_FALSE(clusters.densities(d, &dMax));  // observed, but D_max = 0: still no usable scale
  for (float v : d) EXPECT_EQ(v, 0.f);
}

}  // namespace
}  // namespace quartet

// D_uni clusters (density_clusters.h): a median kd-tree over the measurement points built up
// front, statistics at every level, children used only once each holds enough splats and its two
// random halves agree, and no region ever read as density 0 (the maximum importance).
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <cmath>
#include <vector>

#include "mcmc/density_clusters.h"
#include "sampling/rng.h"

namespace quartet {
namespace {

// n×n points on the plane z = 0 over [0, 1)², every one valid.
struct Grid {
  int n;
  std::vector<vec3> keys;
  std::vector<uint8_t> valid;
  explicit Grid(int side) : n(side), keys(static_cast<size_t>(side) * side), valid(keys.size(), 1) {
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) keys[y * n + x] = vec3((x + 0.5f) / n, (y + 0.5f) / n, 0.f);
  }
};

// One iteration of Poisson-like splats: each point receives `count(x)` deposits of weight
// `weight`, each drawn into a random half, as PhotonEvaluator::splat does.
struct Iteration {
  std::vector<float> half0, half1;
  std::vector<uint32_t> splats;
  std::vector<float> area;
};
template <class Count>
Iteration splatIteration(const Grid& g, Count count, double weight, Rng& rng) {
  Iteration it{std::vector<float>(g.keys.size()), std::vector<float>(g.keys.size()),
               std::vector<uint32_t>(g.keys.size()), std::vector<float>(g.keys.size(), 1.f)};
  for (size_t j = 0; j < g.keys.size(); ++j) {
    const int k = count(g.keys[j]);
    for (int i = 0; i < k; ++i) (rng.uniform() < 0.5f ? it.half0 : it.half1)[j] += weight;
    it.splats[j] = static_cast<uint32_t>(k);
  }
  return it;
}

TEST(DensityClusters, NoDataMeansNoEstimate) {
  Grid g(8);
  DensityClusters clusters;
  clusters.build(g.keys, g.valid);
  clusters.assign(g.keys, g.valid);
  std::vector<float> d(g.keys.size());
  float dMax = -1;
  EXPECT_FALSE(clusters.densities(d, &dMax));  // nothing accumulated: the caller uses σ_D = 1
  std::vector<float> zero(g.keys.size(), 0.f);
  std::vector<uint32_t> none(g.keys.size(), 0);
  std::vector<float> area(g.keys.size(), 1.f);
  clusters.accumulate(zero, zero, none, area);
  EXPECT_FALSE(clusters.densities(d, &dMax));  // observed, but no photon: still no estimate
  EXPECT_EQ(clusters.clustersInUse(), 1u);
}

TEST(DensityClusters, TreeIsAMedianSplitOverThePoints) {
  Grid g(16);  // 256 points, leaves of ≤ 8: 32 leaves, 63 nodes
  DensityClusters clusters;
  clusters.build(g.keys, g.valid);
  EXPECT_EQ(clusters.nodeCount(), 63u);
  // Invalid points take no part in the tree.
  std::fill(g.valid.begin() + 128, g.valid.end(), 0);
  clusters.build(g.keys, g.valid);
  EXPECT_EQ(clusters.nodeCount(), 31u);
}

// The tree is split level by level in parallel: the same leaves, numbered alike, with one or
// two threads, over random points with duplicates (coincident points stay in one leaf).
TEST(DensityClusters, TreeIsTheSameWhateverTheThreadCount) {
  Rng rng(3);
  std::vector<vec3> keys(20000);
  for (vec3& k : keys) k = vec3(rng.uniform(), rng.uniform(), 0.1f * rng.uniform());
  for (size_t j = 0; j < keys.size(); j += 7) keys[j] = keys[j / 2];
  std::vector<uint8_t> valid(keys.size(), 1);
  for (size_t j = 0; j < valid.size(); j += 11) valid[j] = 0;
  std::vector<int32_t> leaves[2];
  size_t nodes[2] = {0, 0};
  for (int t = 0; t < 2; ++t) {
    tbb::task_arena arena(t + 1);
    DensityClusters clusters;
    arena.execute([&] {
      clusters.build(keys, valid);
      clusters.assign(keys, valid);
    });
    nodes[t] = clusters.nodeCount();
    leaves[t].assign(clusters.leaves().begin(), clusters.leaves().end());
  }
  EXPECT_EQ(nodes[0], nodes[1]);
  EXPECT_GT(nodes[0], 2 * keys.size() / 8 / 2);  // leaves of ≤ 8 points, most of > 4
  EXPECT_EQ(leaves[0], leaves[1]);
  for (size_t j = 0; j < keys.size(); ++j) EXPECT_EQ(leaves[0][j] >= 0, valid[j] != 0) << j;
}

TEST(DensityClusters, UniformDensityIsRecoveredAndTheTreeRefines) {
  Grid g(16);
  DensityClusters::Settings s;
  s.minSplats = 200;
  DensityClusters clusters(s);
  clusters.build(g.keys, g.valid);
  clusters.assign(g.keys, g.valid);
  Rng rng(1);
  for (int i = 0; i < 20; ++i) {
    Iteration it = splatIteration(
        g, [](vec3) { return 40; }, 0.01, rng);
    clusters.accumulate(it.half0, it.half1, it.splats, it.area);
  }
  std::vector<float> d(g.keys.size());
  float dMax = 0;
  ASSERT_TRUE(clusters.densities(d, &dMax));
  for (float v : d) EXPECT_NEAR(v, 0.4f, 1e-5f);  // 40 × 0.01 per unit area per iteration
  EXPECT_GT(clusters.clustersInUse(), 8u);        // agreeing halves and enough splats: refined
}

TEST(DensityClusters, ChildrenWaitForEnoughSplatsInEach) {
  Grid g(16);
  DensityClusters::Settings s;
  s.minSplats = 100000;  // more than any node will hold
  DensityClusters clusters(s);
  clusters.build(g.keys, g.valid);
  clusters.assign(g.keys, g.valid);
  Rng rng(2);
  for (int i = 0; i < 5; ++i) {
    Iteration it = splatIteration(
        g, [](vec3 p) { return p.x < 0.5f ? 40 : 10; }, 0.01, rng);
    clusters.accumulate(it.half0, it.half1, it.splats, it.area);
  }
  std::vector<float> d(g.keys.size());
  float dMax = 0;
  ASSERT_TRUE(clusters.densities(d, &dMax));
  EXPECT_EQ(clusters.clustersInUse(), 1u);         // only the root
  for (float v : d) EXPECT_NEAR(v, 0.25f, 1e-5f);  // the mean of 0.4 and 0.1
}

TEST(DensityClusters, RefinementSeparatesDenseFromSparseAndNeverReadsZero) {
  Grid g(32);
  DensityClusters::Settings s;
  s.minSplats = 2000;
  DensityClusters clusters(s);
  clusters.build(g.keys, g.valid);
  clusters.assign(g.keys, g.valid);
  Rng rng(3);
  // Dense on the left, sparse on the right, and a corner that never receives a photon.
  const auto count = [](vec3 p) { return p.x > 0.85f && p.y > 0.85f ? 0 : (p.x < 0.5f ? 40 : 10); };
  for (int i = 0; i < 40; ++i) {
    Iteration it = splatIteration(g, count, 0.01, rng);
    clusters.accumulate(it.half0, it.half1, it.splats, it.area);
  }
  std::vector<float> d(g.keys.size());
  float dMax = 0;
  ASSERT_TRUE(clusters.densities(d, &dMax));
  EXPECT_NEAR(d[10 * 32 + 4], 0.4f, 0.03f);   // left
  EXPECT_NEAR(d[10 * 32 + 20], 0.1f, 0.01f);  // right
  EXPECT_NEAR(dMax, 0.4f, 0.03f);
  // The photon-less corner reads the cluster above it, which has data: D > 0 there, so σ_D
  // stays bounded well below 1/ε_D.
  EXPECT_GT(d[31 * 32 + 31], 0.f);
  for (float v : d) EXPECT_GT(v, 0.f);
}

TEST(DensityClusters, PointsFindTheirClusterByPositionAfterTheyMove) {
  Grid g(16);
  DensityClusters::Settings s;
  s.minSplats = 500;
  DensityClusters clusters(s);
  clusters.build(g.keys, g.valid);
  Rng rng(4);
  for (int i = 0; i < 30; ++i) {
    // Points jitter within their pixel every iteration, as the camera pass's do.
    Grid moved = g;
    for (auto& k : moved.keys)
      k += vec3((rng.uniform() - 0.5f) / 16, (rng.uniform() - 0.5f) / 16, 0.f);
    clusters.assign(moved.keys, moved.valid);
    Iteration it = splatIteration(
        moved, [](vec3 p) { return p.x < 0.5f ? 40 : 10; }, 0.01, rng);
    clusters.accumulate(it.half0, it.half1, it.splats, it.area);
  }
  clusters.assign(g.keys, g.valid);
  std::vector<float> d(g.keys.size());
  float dMax = 0;
  ASSERT_TRUE(clusters.densities(d, &dMax));
  EXPECT_NEAR(d[8 * 16 + 1], 0.4f, 0.04f);
  EXPECT_NEAR(d[8 * 16 + 14], 0.1f, 0.015f);
}

TEST(DensityClusters, ImageKeysPartitionPixels) {
  const auto keys = DensityClusters::imageKeys(4, 2);
  ASSERT_EQ(keys.size(), 8u);
  EXPECT_EQ(keys[5], vec3(1.5f, 1.5f, 0.f));
}

}  // namespace
}  // namespace quartet

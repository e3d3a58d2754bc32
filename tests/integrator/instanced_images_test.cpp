// Instanced and flattened storage of the same scene render the same image, up to noise, with
// every method (render_methods.h); a furnace whose closed emitter is a mirrored, unevenly scaled
// instance keeps the Neumann-series radiance. Both scenes: instanced_scenes.h.
#include <gtest/gtest.h>

#include <cmath>

#include "instanced_scenes.h"
#include "integrator/progressive_integrator.h"
#include "integrator/render_methods.h"
#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

constexpr int kSize = 20, kBlock = 4, kRuns = 4;

std::vector<float> render(const LoadedScene& ls, std::string_view method, uint64_t seed, int steps,
                          int maxDepth = 16) {
  PhotonSettings s;
  s.width = s.height = kSize;
  s.photonsPerIteration = 8000;
  s.seedCandidates = 4000;
  s.maxDepth = maxDepth;
  s.seed = seed;
  auto integrator = makeIntegrator(ls.scene, *ls.bvh, ls.camera, method, s);
  for (int i = 0; i < steps; ++i) integrator->step();
  return integrator->radiance();
}

// Luminance averaged over kBlock × kBlock pixel blocks: per-block noise is closer to normal than
// per-pixel noise (SPPM pixels share photons, MCMC images are correlated), which the z-scores
// below assume.
std::vector<double> blockMeans(const std::vector<float>& rgb) {
  const int n = kSize / kBlock;
  std::vector<double> blocks(n * n, 0.0);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const size_t i = 3 * (size_t(y) * kSize + x);
      blocks[(y / kBlock) * n + x / kBlock] +=
          luminance(vec3(rgb[i], rgb[i + 1], rgb[i + 2])) / (kBlock * kBlock);
    }
  return blocks;
}

struct RunSet {
  std::vector<std::vector<double>> blocks;  // per run
  Spread imageMean;
};

RunSet runs(const LoadedScene& ls, std::string_view method, uint64_t firstSeed, int steps) {
  RunSet r;
  std::vector<double> means;
  for (int run = 0; run < kRuns; ++run) {
    const std::vector<float> image = render(ls, method, firstSeed + run, steps);
    r.blocks.push_back(blockMeans(image));
    means.push_back(imageMean(image));
  }
  r.imageMean = spreadOf(means);
  return r;
}

const LoadedScene& cornell(GeometryLayout layout) {
  static const std::string path = instancedCornellBox();
  static LoadedScene instanced(path, GeometryLayout::Instanced);
  static LoadedScene flattened(path, GeometryLayout::Flattened);
  return layout == GeometryLayout::Instanced ? instanced : flattened;
}

class InstancedImageTest : public ::testing::TestWithParam<std::string_view> {};

TEST_P(InstancedImageTest, InstancedAndFlattenedAgreeUpToNoise) {
  const LoadedScene& in = cornell(GeometryLayout::Instanced);
  const LoadedScene& flat = cornell(GeometryLayout::Flattened);
  ASSERT_EQ(in.scene.instances.size(), 4u);
  ASSERT_TRUE(flat.scene.instances.empty());
  const std::string_view method = GetParam();
  const int steps = method == "pt" ? 16 : 4;
  // Independent seeds for the two layouts, so the runs are independent samples of each.
  const RunSet a = runs(in, method, 10, steps), b = runs(flat, method, 50, steps);
  // The image means: 4.5 combined standard errors of the run means.
  const double se = std::hypot(a.imageMean.stdErr, b.imageMean.stdErr);
  EXPECT_NEAR(a.imageMean.mean, b.imageMean.mean, 4.5 * se + 1e-9) << method;
  // Per block, Welch's z of the two run means: with kRuns runs each the statistic has about 6
  // degrees of freedom, for which |t| > 5 has probability ≈ 0.25%; of 25 blocks at most one may
  // exceed it (a wrong transform, normal or emitter shifts whole regions by far more).
  const size_t blocks = a.blocks[0].size();
  int outliers = 0;
  for (size_t k = 0; k < blocks; ++k) {
    std::vector<double> va, vb;
    for (int r = 0; r < kRuns; ++r) va.push_back(a.blocks[r][k]), vb.push_back(b.blocks[r][k]);
    const Spread sa = spreadOf(va), sb = spreadOf(vb);
    const double err = std::hypot(sa.stdErr, sb.stdErr);
    const double z = std::fabs(sa.mean - sb.mean) / (err + 1e-6 * (sa.mean + sb.mean) + 1e-12);
    if (z > 5.0) {
      ++outliers;
      ADD_FAILURE_AT(__FILE__, __LINE__)
          << method << " block " << k << ": " << sa.mean << " vs " << sb.mean << " (z " << z << ")";
    }
  }
  EXPECT_LE(outliers, 1) << method;
}

std::string testName(const ::testing::TestParamInfo<std::string_view>& info) {
  std::string n(info.param);
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

std::vector<std::string_view> allMethods() {
  std::vector<std::string_view> names;
  for (const RenderMethod& m : kRenderMethods) names.push_back(m.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Methods, InstancedImageTest, ::testing::ValuesIn(allMethods()), testName);

class InstancedFurnaceTest : public ::testing::TestWithParam<std::string_view> {};

// The furnace (furnace_test.cpp) holds for any closed shape of uniform albedo and emission:
// radiance Le Σ_{k ≤ D} ρ^k, here under a mirroring, non-uniform instance transform.
TEST_P(InstancedFurnaceTest, ImageMeanMatchesTheNeumannSeries) {
  static const LoadedScene ls(instancedFurnace(), GeometryLayout::Instanced);
  ASSERT_EQ(ls.scene.instances.size(), 2u);
  ASSERT_TRUE(ls.scene.instances[0].mirrored);
  const int depth = 16;
  const double expected = (1.0 - std::pow(0.5, depth + 1)) / 0.5;
  std::vector<double> means;
  for (int run = 0; run < 5; ++run)
    means.push_back(imageMean(render(ls, GetParam(), 100 + run, 8, depth)));
  const Spread sp = spreadOf(means);
  // As furnace_test.cpp: 4 standard errors across runs plus 1% for the density estimate's bias
  // on the tessellated, curved surface at early radii.
  EXPECT_NEAR(sp.mean, expected, 4 * sp.stdErr + 0.01 * expected) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Methods, InstancedFurnaceTest, ::testing::ValuesIn(allMethods()),
                         testName);

}  // namespace
}  // namespace quartet

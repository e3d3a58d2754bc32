// The disc kernel (camera/hit_key.h) keeps every photon a surface should receive: in furnaces
// whose exact radiance is 2 everywhere — flat walls and their corners, a concave sphere, convex
// spheres larger and smaller than the SPPM radius — flat and curved pixels both stay at 2. A
// kernel as thin on curved surfaces as on flat ones (kCurvatureMargin 0) loses the photons at
// the rim of the convex spheres' discs: their pixels read 1.87 (sppm) and 1.84 (fourchain) in
// place of 2.02 and 2.02 (stdErr ≤ 0.016); the concave sphere of radius 1 is barely affected.
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <string>
#include <vector>

#include "../integrator/photon_test_util.h"
#include "hard_scenes.h"

namespace quartet {
namespace {

constexpr int kSize = 32, kRuns = 6;

// Which pixels see a curved surface (their first measurement point's triangle has κ > 0). The
// jitter moves silhouette pixels between classes from one iteration to the next; that does not
// matter, as the exact value is the same on both.
std::vector<bool> curvedPixels(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera) {
  CameraPassSettings settings;
  settings.width = settings.height = kSize;
  tbb::task_arena arena(1);
  MeasurementPoints mp;
  traceCameraPass(scene, bvh, camera, settings, 0, arena, &mp);
  std::vector<bool> curved(mp.size());
  for (size_t j = 0; j < mp.size(); ++j)
    curved[j] = mp.valid(j) && mp.points[j].curvature.curvature > 0.f;
  return curved;
}

// Photons carry all light but the emission seen directly (DirectLight::Photons: k ≥ 1, half of
// the exact 2), so a lost photon shows undiluted by next-event estimation.
void expectFurnaceValueOnFlatAndCurved(const Scene& scene, const EmbreeBvh& bvh,
                                       const Camera& camera, const std::string& method,
                                       bool expectFlat) {
  const double expected = 2.0 * (1.0 - std::pow(0.5, kDefaultMaxDepth + 1));
  const std::vector<bool> curved = curvedPixels(scene, bvh, camera);
  std::vector<double> classMeans[2];
  for (int run = 0; run < kRuns; ++run) {
    PhotonSettings s;
    s.width = s.height = kSize;
    s.direct = DirectLight::Photons;
    s.photonsPerIteration = 20000;
    s.seedCandidates = 2000;
    s.seed = 300 + run;
    s.threads = 2;
    PhotonIntegrator integrator(scene, bvh, camera, method, s);
    for (int i = 0; i < 10; ++i) integrator.runIteration();
    const std::vector<float> rgb = integrator.radiance();
    double sum[2] = {0, 0};
    size_t count[2] = {0, 0};
    for (size_t j = 0; j < curved.size(); ++j) {
      sum[curved[j]] += (rgb[3 * j] + rgb[3 * j + 1] + rgb[3 * j + 2]) / 3.0;
      ++count[curved[j]];
    }
    for (int c = 0; c < 2; ++c)
      if (count[c] > 0) classMeans[c].push_back(sum[c] / count[c]);
  }
  ASSERT_EQ(classMeans[1].size(), size_t(kRuns)) << "the camera sees no curved surface";
  ASSERT_EQ(!classMeans[0].empty(), expectFlat);
  for (int c = 0; c < 2; ++c) {
    if (classMeans[c].empty()) continue;
    const test::Spread sp = test::spreadOf(classMeans[c]);
    // 4 standard errors over independent runs (MCMC and shared photons correlate pixels within
    // a run, not across runs), plus 1.5% for SPPM's consistent-but-biased density estimate at
    // these early radii (the disc beyond a corner holds no photons; a sphere smaller than the
    // radius fills less than πr²).
    EXPECT_NEAR(sp.mean, expected, 4 * sp.stdErr + 0.015 * expected)
        << method << (c ? " curved" : " flat") << " stdErr " << sp.stdErr;
  }
}

class FurnaceKernel : public ::testing::TestWithParam<const char*> {};

TEST_P(FurnaceKernel, FlatAndConvexSurfacesKeepTheFurnaceValue) {
  const test::HardScene& hs = test::hardScene("furnace-spheres");
  expectFurnaceValueOnFlatAndCurved(hs.scene, *hs.bvh, hs.camera, GetParam(), true);
}

TEST_P(FurnaceKernel, AConcaveSphereKeepsTheFurnaceValue) {
  static const test::LoadedScene ls("furnace.gltf");
  expectFurnaceValueOnFlatAndCurved(ls.scene, *ls.bvh, ls.camera, GetParam(), false);
}

INSTANTIATE_TEST_SUITE_P(Methods, FurnaceKernel, ::testing::Values("sppm", "fourchain"));

}  // namespace
}  // namespace quartet

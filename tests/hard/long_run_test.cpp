// A long low-resolution fourchain run on a hard scene with an analytic answer: the
// IOR-1 glass cube in a furnace, where the radiance is exactly 2 in every pixel. Over 1000
// iterations the film and the statistics must stay finite and consistent and the error must keep
// falling.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hard_scenes.h"
#include "metrics/error_metrics.h"

namespace quartet {
namespace {

TEST(HardLongRun, FourChainStaysFiniteAndConvergesOnTheIorOneFurnace) {
  const test::HardScene& hs = test::hardScene("ior-one");
  PhotonSettings s;
  s.width = s.height = 8;
  s.photonsPerIteration = 600;  // traced paths: 200 rounds of seed Alg. 1
  s.seedCandidates = 200;
  s.threads = 1;
  s.seed = 11;
  const std::vector<float> exact(3 * 8 * 8, 2.f);
  PhotonIntegrator integrator(hs.scene, *hs.bvh, hs.camera, "fourchain", s);
  double error100 = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    integrator.runIteration();
    if (i % 100 == 0)
      test::expectStablePhotonState(integrator, "after iteration " + std::to_string(i));
    if (i == 100) error100 = computeErrorMetrics(integrator.radiance(), exact).relMse;
  }
  const ErrorMetrics e = computeErrorMetrics(integrator.radiance(), exact);
  // SPPM's variance falls as i^−(2 − 1/α) (r² ∝ i^−(1/α − 1) for a steady photon count), and
  // there is no kernel bias in a constant field: from 100 to 1000 iterations the relMSE should
  // drop to 10^−0.57 ≈ 0.27 of its value. Over 8 seeds it dropped to 0.03–0.53 of it (MCMC
  // runs of 200 rounds, M = 600 light paths, per iteration are strongly correlated); 0.7 fails
  // only an error that has stopped falling.
  EXPECT_LT(e.relMse, 0.7 * error100)
      << "relMSE after 100 iterations " << error100 << ", after 1000 " << e.relMse;
  // The same 8 seeds gave image means of 1.94–2.01: next-event estimation at the box's edges is
  // heavy-tailed (1/d² from the neighbouring wall), so a finite run's mean tends to lie a little
  // low.
  EXPECT_NEAR(e.meanImage, 2.0, 0.1);
}

// With Ψ weighted by the image's MIS and empty D_uni clusters read as density 0 (both since
// fixed), b_3 could collapse ~2500× in one iteration on this scene with direct light from photons,
// and the relMSE grew 5–22× from iteration 100 to 1000 in 3 of 8 seeds. Now no seed's error may
// grow. (Expected ratio ~0.27 from SPPM's i^−(2−1/α) variance decay; "does not grow" is the claim.)
TEST(HardLongRun, NoSeedsErrorGrowsWithDirectLightFromPhotons) {
  const test::HardScene& hs = test::hardScene("ior-one");
  const std::vector<float> exact(3 * 8 * 8, 2.f);
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    PhotonSettings s;
    s.width = s.height = 8;
    s.direct = DirectLight::Photons;
    s.photonsPerIteration = 600;  // 200 rounds of seed Alg. 1
    s.seedCandidates = 200;
    s.threads = 1;
    s.seed = seed;
    PhotonIntegrator integrator(hs.scene, *hs.bvh, hs.camera, "fourchain", s);
    double error100 = 0.0;
    for (int i = 1; i <= 1000; ++i) {
      integrator.runIteration();
      if (i == 100) error100 = computeErrorMetrics(integrator.radiance(), exact).relMse;
    }
    const double error1000 = computeErrorMetrics(integrator.radiance(), exact).relMse;
    EXPECT_LT(error1000, error100)
        << "seed " << seed << ": relMSE " << error100 << " at 100, " << error1000 << " at 1000";
  }
}

// b_3/b_2 = E_L2[D] (seed Alg. 4) must stay stationary once D_uni has data;
// with Ψ weighted by the image's MIS and image-space clusters reading empty regions as
// density 0, it drifted from 1.0 to ~0.25 within 40 iterations. Door-ajar at 32², M = 3·10⁴:
// the mean of b_3/b_2 over iterations 151–200 is within 25% of its mean over 51–100 (each a
// mean of 50 noisy ratios; their iteration-to-iteration spread measured ~10%). Measured: 0.605
// then 0.616. With the image-weighted Ψ put back alone (3D clusters kept) it reads 0.497 then
// 0.512: lower but also stationary here, so this test guards the drift, not that one bug; the
// toy test ReplicaSet.DensityEstimateIsUnbiasedWhicheverChainsRun is the one that catches it.
TEST(HardLongRun, SpatialTargetNormalizationIsStationary) {
  const Scene scene = loadGltfScene(std::string(QUARTET_ASSETS_DIR) + "/scenes/door-ajar.gltf");
  const EmbreeBvh bvh(scene);
  const Camera camera = selectCamera(scene, "", nullptr);
  PhotonSettings s;
  s.width = s.height = 32;
  s.photonsPerIteration = 30000;
  s.seedCandidates = 20000;
  s.seed = 3;
  PhotonIntegrator integrator(scene, bvh, camera, "fourchain", s);
  for (int i = 0; i < 200; ++i) integrator.runIteration();
  const auto& b2 = integrator.stats().chains[2].normalizationHistory;
  const auto& b3 = integrator.stats().chains[3].normalizationHistory;
  ASSERT_EQ(b2.size(), 200u);
  auto meanRatio = [&](size_t from, size_t to) {
    double sum = 0.0;
    for (size_t i = from; i < to; ++i) sum += b3[i] / b2[i];
    return sum / double(to - from);
  };
  const double early = meanRatio(50, 100), late = meanRatio(150, 200);
  EXPECT_NEAR(late / early, 1.0, 0.25) << "E_L2[D] " << early << " then " << late;
}

}  // namespace
}  // namespace quartet

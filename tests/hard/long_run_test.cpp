// A long low-resolution fourchain run on a hard scene with an analytic answer (issue 6): the
// IOR-1 glass cube in a furnace, where the radiance is exactly 2 in every pixel. Over 1000
// iterations the film and the statistics must stay finite and consistent and the error must keep
// falling.
#include <gtest/gtest.h>

#include <vector>

#include "hard_scenes.h"
#include "metrics/error_metrics.h"

namespace quartet {
namespace {

TEST(HardLongRun, FourChainStaysFiniteAndConvergesOnTheIorOneFurnace) {
  const test::HardScene& hs = test::hardScene("ior-one");
  PhotonSettings s;
  s.method = "fourchain";
  s.width = s.height = 8;
  s.photonsPerIteration = 600;  // traced paths: 200 rounds of seed Alg. 1
  s.seedCandidates = 200;
  s.threads = 1;
  s.seed = 11;
  const std::vector<float> exact(3 * 8 * 8, 2.f);
  PhotonIntegrator integrator(hs.scene, *hs.bvh, hs.camera, s);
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
  // runs of 200 paths per iteration are strongly correlated); 0.7 fails only an error that has
  // stopped falling.
  EXPECT_LT(e.relMse, 0.7 * error100)
      << "relMSE after 100 iterations " << error100 << ", after 1000 " << e.relMse;
  // The same 8 seeds gave image means of 1.94–2.01: next-event estimation at the box's edges is
  // heavy-tailed (1/d² from the neighbouring wall), so a finite run's mean tends to lie a little
  // low.
  EXPECT_NEAR(e.meanImage, 2.0, 0.1);
}

}  // namespace
}  // namespace quartet

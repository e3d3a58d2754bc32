// Direct light's effort follows the light pass's (photon_iteration_steps.cpp, kDirectRayShare):
// next-event samples per measurement point are a tenth of the light pass's rays per
// valid point, so the share of an iteration's rays that direct light gets is the same whatever
// the method and M, and at equal time its noise does not depend on the photon method.
#include <gtest/gtest.h>

#include "photon_test_util.h"

namespace quartet {
namespace {

int directSamplesAfterTwoIterations(const test::LoadedScene& ls, const std::string& method,
                                    uint64_t photons) {
  PhotonSettings s;
  s.width = s.height = 32;
  s.photonsPerIteration = photons;
  s.seedCandidates = 2000;
  s.threads = 2;
  PhotonIntegrator integrator(ls.scene, *ls.bvh, ls.camera, method, s);
  integrator.runIteration();
  EXPECT_EQ(integrator.stats().directSamples, 1)
      << "the first iteration has no light pass to follow";
  integrator.runIteration();
  return integrator.stats().directSamples;
}

TEST(DirectEffort, SamplesPerPointGrowWithTheLightPassAndAgreeAcrossMethods) {
  static const test::LoadedScene ls("cornell-box.gltf");
  const int sppmSmall = directSamplesAfterTwoIterations(ls, "sppm", 10000);
  const int sppmLarge = directSamplesAfterTwoIterations(ls, "sppm", 40000);
  const int fourchain = directSamplesAfterTwoIterations(ls, "fourchain", 40000);
  // 4× the paths, 4× the rays: 4× the samples, up to the rounding of the smaller one.
  EXPECT_GE(sppmSmall, 2);
  EXPECT_NEAR(double(sppmLarge) / sppmSmall, 4.0, 4.0 * 0.5 / sppmSmall + 0.2);
  // fourchain traces the same M paths per iteration (M counts traced paths); its rays per path
  // differ only by which paths the chains choose (longer ones: measured 15 against sppm's 12),
  // never by the 2× an iteration's extra cost would give if effort followed time per iteration.
  EXPECT_NEAR(double(fourchain) / sppmLarge, 1.0, 0.5);
}

}  // namespace
}  // namespace quartet

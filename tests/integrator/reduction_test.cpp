// The Metropolis machinery must reduce to plain Monte Carlo when its chains are made
// independence samplers, and burn-in must not bias the image (method.md §7.3: a public
// implementation drifted +8% after 11 iterations and +16% after 52 from discarding).
#include <gtest/gtest.h>

#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

const LoadedScene& box() {
  static LoadedScene ls("cornell-box.gltf");
  return ls;
}

PhotonSettings settings(uint64_t seed) {
  PhotonSettings s;
  s.width = s.height = 16;
  s.photonsPerIteration = 8000;
  s.seed = seed;
  s.seedCandidates = 4000;
  return s;
}

Spread meansOver(const char* method, int runs, int iterations, PhotonSettings base) {
  std::vector<double> means;
  for (int run = 0; run < runs; ++run) {
    PhotonSettings s = base;
    s.seed = base.seed + run;
    means.push_back(imageMean(renderPhotons(box(), method, s, iterations)));
  }
  return spreadOf(means);
}

TEST(Reduction, IndependenceSamplingChainsReproduceUniformSppm) {
  // Same camera pass, radius schedule and seeds' camera streams: the two estimators differ only
  // in how light paths are drawn, so their run means agree within the combined 4σ (plus 1%:
  // the radius schedules differ slightly since M_j counts the paths each method traces).
  PhotonSettings independent = settings(500);
  independent.independentProposals = true;
  const Spread a = meansOver("fourchain", 5, 6, independent);
  const Spread b = meansOver("sppm", 5, 6, settings(500));
  EXPECT_NEAR(a.mean, b.mean, 4 * std::hypot(a.stdErr, b.stdErr) + 0.01 * b.mean)
      << a.mean << " ± " << a.stdErr << " vs " << b.mean << " ± " << b.stdErr;
}

TEST(Reduction, MeanRadianceDoesNotDriftWithIterationsWithOrWithoutBurnIn) {
  for (int burnIn : {0, 200}) {
    PhotonSettings s = settings(900);
    s.burnIn = burnIn;
    const Spread early = meansOver("fourchain", 5, 4, s);
    const Spread late = meansOver("fourchain", 5, 24, s);
    // The drift reported for the public implementation is ≥ 8%; 4σ + 1.5% (SPPM's own bias
    // change as radii shrink) would catch it.
    EXPECT_NEAR(late.mean, early.mean,
                4 * std::hypot(early.stdErr, late.stdErr) + 0.015 * early.mean)
        << "burn-in " << burnIn << ": " << early.mean << " → " << late.mean;
  }
}

}  // namespace
}  // namespace quartet

namespace quartet {
namespace {

TEST(ChainImages, SumToThePhotonTerm) {
  // In the furnace with direct light through photons, the camera pass adds only the emission
  // seen directly (Le = 1 exactly), so radiance − Σ_c chain images = 1 at every pixel.
  static test::LoadedScene ls("furnace.gltf");
  PhotonSettings s;
  s.width = s.height = 8;
  s.photonsPerIteration = 3000;
  s.seedCandidates = 1000;
  s.direct = DirectLight::Photons;
  PhotonIntegrator integrator(ls.scene, *ls.bvh, ls.camera, "fourchain", s);
  for (int i = 0; i < 3; ++i) integrator.runIteration();
  const std::vector<float> total = integrator.radiance();
  std::vector<double> sum(total.size(), 0.0);
  for (int c = 0; c < kChainCount; ++c) {
    const std::vector<float> chain = integrator.chainRadiance(c);
    double mass = 0;
    for (size_t i = 0; i < chain.size(); ++i) sum[i] += chain[i], mass += chain[i];
    EXPECT_GT(mass, 0.0) << "chain " << c << " contributes nothing";
  }
  for (size_t i = 0; i < total.size(); ++i) EXPECT_NEAR(total[i] - sum[i], 1.0, 1e-4) << i;
  EXPECT_TRUE(integrator.chainRadiance(7).size() == total.size());
}

}  // namespace
}  // namespace quartet

// Photon methods against the path tracer on the Cornell box with glass and mirror spheres
// (caustics: L S D E paths through both spheres), consistency as iterations grow, exact
// reproducibility, and the door-ajar scene where the four-chain target must pay off.
#include <gtest/gtest.h>

#include <cstring>

#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

constexpr int kSize = 24;

PhotonSettings smallSettings(uint64_t seed) {
  PhotonSettings s;
  s.width = s.height = kSize;
  s.photonsPerIteration = 10000;
  s.seed = seed;
  s.seedCandidates = 5000;
  return s;
}

const LoadedScene& spheres() {
  static LoadedScene ls("cornell-spheres.gltf");
  return ls;
}
const std::vector<float>& spheresReference() {
  // 1024 spp at 24×24: the reference mean's own relative standard error is ~0.1%, far below the
  // tolerances below.
  static std::vector<float> ref = renderReference(spheres(), kSize, kSize, 1024);
  return ref;
}

class AgreementTest : public ::testing::TestWithParam<const char*> {};

TEST_P(AgreementTest, ImageMeanAgreesWithThePathTracer) {
  std::vector<double> means;
  for (int run = 0; run < 4; ++run)
    means.push_back(imageMean(renderPhotons(spheres(), GetParam(), smallSettings(10 + run), 6)));
  Spread sp = spreadOf(means);
  const double ref = imageMean(spheresReference());
  // 4σ across independent runs plus 3% for SPPM's finite-radius bias after 6 iterations (blur
  // of the caustic and of the walls' corners; it vanishes as r → 0, see the next test).
  EXPECT_NEAR(sp.mean, ref, 4 * sp.stdErr + 0.03 * ref) << GetParam() << " stdErr " << sp.stdErr;
}

TEST_P(AgreementTest, ErrorFallsAsIterationsGrow) {
  // relMSE against the reference after 3 and after 24 iterations, summed over 3 seeds: SPPM's
  // error (variance + bias²) must fall with iterations for every method.
  double early = 0, late = 0;
  for (int run = 0; run < 3; ++run) {
    PhotonIntegrator integrator(spheres().scene, *spheres().bvh, spheres().camera, GetParam(),
                                smallSettings(70 + run));
    for (int i = 0; i < 24; ++i) {
      integrator.runIteration();
      if (i == 2) early += computeErrorMetrics(integrator.radiance(), spheresReference()).relMse;
    }
    late += computeErrorMetrics(integrator.radiance(), spheresReference()).relMse;
  }
  EXPECT_LT(late, 0.7 * early) << GetParam() << " early " << early << " late " << late;
}

INSTANTIATE_TEST_SUITE_P(Methods, AgreementTest, ::testing::Values("sppm", "rapt", "fourchain"),
                         [](const auto& info) { return std::string(info.param); });

TEST(PhotonIntegrator, SameSeedAndThreadCountReproduceTheImageExactly) {
  std::vector<float> images[2];
  for (int k = 0; k < 2; ++k) {
    PhotonSettings s = smallSettings(5);
    s.threads = 2;
    images[k] = renderPhotons(spheres(), "fourchain", s, 3);
  }
  ASSERT_EQ(images[0].size(), images[1].size());
  EXPECT_EQ(std::memcmp(images[0].data(), images[1].data(), images[0].size() * sizeof(float)), 0);
}

TEST(PhotonIntegrator, StatisticsAreConsistent) {
  PhotonIntegrator integrator(spheres().scene, *spheres().bvh, spheres().camera, "fourchain",
                              smallSettings(9));
  for (int i = 0; i < 3; ++i) integrator.runIteration();
  const PhotonStats& st = integrator.stats();
  EXPECT_EQ(st.iterations, 3u);
  EXPECT_EQ(st.droppedNonFinite, 0u);
  EXPECT_GT(st.visibleFraction, 0.0);
  EXPECT_LE(st.visibleFraction, 1.0);
  EXPECT_TRUE(st.visiblePathFound);
  for (int c = 0; c < kChainCount; ++c) {
    const ChainReport& r = st.chains[c];
    EXPECT_TRUE(r.enabled);
    EXPECT_LE(r.acceptsTotal, r.proposalsTotal);
    EXPECT_GT(r.normalization, 0.0);
    EXPECT_TRUE(std::isfinite(r.normalization));
    EXPECT_EQ(r.normalizationHistory.size(), 3u);
  }
  // b_1 is the fraction of uniform paths that are visible (method.md §3.3), estimated from the
  // same L0 samples as the visible fraction of the last iteration: they agree to sampling noise.
  EXPECT_NEAR(st.chains[1].normalization, st.visibleFraction, 0.05);
  // M = 10000 traced paths per iteration, three per round of seed Alg. 1 (fewer when RAPT's
  // schedule skips L1's mutation after a visible uniform path): L0 and L3 take one sample per
  // round, L1 and L2 one between them.
  EXPECT_GE(st.chains[0].samplesTotal, 3u * 10000u / 3);
  EXPECT_LE(st.chains[0].samplesTotal, 3u * 10000u / 2);
  // A chain takes no sample in a step from a stale state (method.md §7.2).
  EXPECT_LE(st.chains[1].samplesTotal + st.chains[2].samplesTotal, st.chains[0].samplesTotal);
  EXPECT_GE(st.chains[1].samplesTotal + st.chains[2].samplesTotal + st.chains[1].staleSteps +
                st.chains[2].staleSteps,
            st.chains[0].samplesTotal);
  EXPECT_LE(st.chains[3].samplesTotal, st.chains[0].samplesTotal);
  EXPECT_GE(st.chains[3].samplesTotal + st.chains[3].staleSteps, st.chains[0].samplesTotal);
  EXPECT_GE(st.lightPaths, 3u * 10000u);
  for (int p = 0; p < 3; ++p)
    EXPECT_LE(st.exchanges[p].acceptsTotal, st.exchanges[p].attemptsTotal);
}

TEST(DoorAjar, FourChainBeatsUniformSppmAtEqualIterations) {
  static LoadedScene ls("door-ajar.gltf");
  // The reference is itself noisy (the path tracer struggles here too); both methods are
  // judged against the same one, and the gap measured during development is ~7× in relMSE.
  // 48²: at 24² the footprint-sized kernels leak light round the door (+20% in the mean for
  // every method), a bias that hides the variance the chains remove.
  constexpr int size = 2 * kSize;
  const std::vector<float> ref = renderReference(ls, size, size, 2048);
  double sppm = 0, fourchain = 0;
  double visible = 1;
  for (int run = 0; run < 3; ++run) {
    for (const char* method : {"sppm", "fourchain"}) {
      PhotonSettings s = smallSettings(300 + run);
      s.radiusScale =
          1.f;  // the visible fraction below is a property of the scene at the footprint radius
      s.width = s.height = size;
      PhotonIntegrator integrator(ls.scene, *ls.bvh, ls.camera, method, s);
      for (int i = 0; i < 6; ++i) integrator.runIteration();
      const double e = computeErrorMetrics(integrator.radiance(), ref).relMse;
      (std::string(method) == "sppm" ? sppm : fourchain) += e;
      if (std::string(method) == "sppm")
        visible = std::min(visible, integrator.stats().visibleFraction);
    }
  }
  EXPECT_LT(visible, 0.02);  // light reaches the visible room only through the gap
  EXPECT_LT(fourchain, 0.5 * sppm) << "fourchain " << fourchain << " sppm " << sppm;
}

}  // namespace
}  // namespace quartet

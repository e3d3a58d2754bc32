// Every photon method in the furnace (closed diffuse sphere, ρ = 0.5, Le = 1): radiance is
// Le Σ_{k ≤ D} ρ^k everywhere (2 for D → ∞). Light reaches the camera pass directly (Le), by
// next-event estimation (one bounce) and by photons (k ≥ 2 with k + d_j ≤ D).
#include <gtest/gtest.h>

#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

struct Case {
  const char* method;
  int maxDepth;
  DirectLight direct;
};

class FurnacePhotonTest : public ::testing::TestWithParam<Case> {};

TEST_P(FurnacePhotonTest, ImageMeanMatchesTheNeumannSeries) {
  static LoadedScene ls("furnace.gltf");
  const Case c = GetParam();
  const double expected = (1.0 - std::pow(0.5, c.maxDepth + 1)) / 0.5;
  std::vector<double> means;
  for (int run = 0; run < 5; ++run) {
    PhotonSettings s;
    s.width = s.height = 16;
    s.photonsPerIteration = 6000;
    s.maxDepth = c.maxDepth;
    s.direct = c.direct;
    s.seed = 100 + run;
    s.seedCandidates = 2000;
    means.push_back(imageMean(renderPhotons(ls, c.method, s, 8)));
  }
  Spread sp = spreadOf(means);
  // 4 standard errors across independent runs (MCMC correlation stays inside a run), plus 1%
  // for the density estimate's bias on the curved, tessellated sphere at these early radii
  // (SPPM is consistent, not unbiased); measured at ~0.3%.
  EXPECT_NEAR(sp.mean, expected, 4 * sp.stdErr + 0.01 * expected)
      << c.method << " depth " << c.maxDepth << " stdErr " << sp.stdErr;
}

INSTANTIATE_TEST_SUITE_P(Methods, FurnacePhotonTest,
                         ::testing::Values(Case{"sppm", 16, DirectLight::NextEvent},
                                           Case{"rapt", 16, DirectLight::NextEvent},
                                           Case{"fourchain", 16, DirectLight::NextEvent},
                                           Case{"l0l3", 16, DirectLight::NextEvent},
                                           Case{"l0l1l3", 16, DirectLight::NextEvent},
                                           Case{"fourchain-nomis", 16, DirectLight::NextEvent},
                                           Case{"fourchain", 16, DirectLight::Photons},
                                           Case{"sppm", 2, DirectLight::NextEvent},
                                           Case{"fourchain", 3, DirectLight::Photons}),
                         [](const auto& info) {
                           std::string n =
                               std::string(info.param.method) + "_d" +
                               std::to_string(info.param.maxDepth) +
                               (info.param.direct == DirectLight::Photons ? "_photons" : "_nee");
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace quartet

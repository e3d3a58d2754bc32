// Every hard scene × every method at 16×16: the film stays finite
// and non-negative and the statistics stay consistent after every iteration. The photon
// methods run 2 workers so that the pooled counters (and their min/max merges) are exercised.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "hard_scenes.h"

namespace quartet {
namespace {

using test::hardScene;

constexpr int kSize = 16;
constexpr int kIterations = 4;

// The path tracer and every photon method Quartet has (photon_methods.h), new ones included.
std::vector<std::string> allMethods() {
  std::vector<std::string> methods{"pt"};
  for (const PhotonMethod& m : kPhotonMethods) methods.emplace_back(m.name);
  return methods;
}

PhotonSettings tinySettings() {
  PhotonSettings s;
  s.width = s.height = kSize;
  s.photonsPerIteration = 2000;
  s.seedCandidates = 1000;
  s.threads = 2;
  s.seed = 6;
  return s;
}

class HardStability : public ::testing::TestWithParam<std::tuple<const char*, std::string>> {};

TEST_P(HardStability, FilmFiniteAndStatisticsConsistent) {
  const auto [name, method] = GetParam();
  const test::HardScene& hs = hardScene(name);
  if (method == "pt") {
    PathTracerSettings s;
    s.width = s.height = kSize;
    s.threads = 2;
    PathTracer pt(hs.scene, *hs.bvh, hs.camera, s);
    for (int i = 0; i < 16; ++i) pt.renderPass();
    EXPECT_TRUE(test::finiteNonNegative(pt.film().meanRgb()));
    EXPECT_EQ(pt.stats().droppedNonFinite, 0u);
    EXPECT_EQ(pt.stats().samples, 16u * kSize * kSize);
    return;
  }
  PhotonIntegrator integrator(hs.scene, *hs.bvh, hs.camera, method, tinySettings());
  for (int i = 0; i < kIterations; ++i) {
    integrator.runIteration();
    test::expectStablePhotonState(integrator, "after iteration " + std::to_string(i + 1));
  }
  EXPECT_GT(integrator.stats().validPoints, 0u) << "the camera sees nothing";
}

std::string caseName(const ::testing::TestParamInfo<HardStability::ParamType>& info) {
  std::string n = std::get<0>(info.param) + ("_" + std::get<1>(info.param));
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(ScenesByMethods, HardStability,
                         ::testing::Combine(::testing::ValuesIn(test::kHardScenes),
                                            ::testing::ValuesIn(allMethods())),
                         caseName);

}  // namespace
}  // namespace quartet

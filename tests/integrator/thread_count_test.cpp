// Uniform SPPM splits its light paths into streams that do not depend on the thread count up to
// 4 threads (photon_integrator.cpp, replicaUnitCount), and so does the radius probe
// (initial_radius.cpp): one to four threads trace the same paths. The streams are taken
// by whichever thread is free, so this also checks that no stream's result depends on where it
// ran.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "photon_test_util.h"

namespace quartet {
namespace {

struct Render {
  std::vector<float> radiance;
  PhotonStats stats;
};

Render render(int threads) {
  PhotonSettings s;
  s.width = 24;
  s.height = 16;
  s.photonsPerIteration = 20000;
  s.seed = 3;
  s.threads = threads;  // the radius scale is left to the probe
  PhotonIntegrator integrator(test::cornellBox().scene, *test::cornellBox().bvh,
                              test::cornellBox().camera, "sppm", s);
  for (int i = 0; i < 3; ++i) integrator.runIteration();
  return {integrator.radiance(), integrator.stats()};
}

TEST(ThreadCount, SppmTracesTheSamePathsOnOneToFourThreads) {
  const Render one = render(1);
  for (int threads : {2, 3, 4}) {
    const Render other = render(threads);
    // The same paths: the integer counts agree exactly, the probe's choice too.
    EXPECT_EQ(other.stats.lightPaths, one.stats.lightPaths) << threads;
    EXPECT_EQ(other.stats.deposits, one.stats.deposits) << threads;
    EXPECT_EQ(other.stats.radiusScale, one.stats.radiusScale) << threads;
    // The chunks between merges are sized per thread, so the float sums are added in another
    // order: the values differ by rounding only (measured ≤ 4e-7 relative, three quarters of
    // them equal), where a different seed moves the pixels by 10–100 %.
    ASSERT_EQ(other.radiance.size(), one.radiance.size());
    size_t off = 0;
    for (size_t i = 0; i < one.radiance.size(); ++i) {
      const float a = one.radiance[i], b = other.radiance[i];
      off += !(std::fabs(a - b) <= 1e-4f * std::max(std::fabs(a), std::fabs(b)) + 1e-7f);
    }
    EXPECT_EQ(off, 0u) << threads << " threads: values off by more than rounding";
  }
}

}  // namespace
}  // namespace quartet

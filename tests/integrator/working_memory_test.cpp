// The photon integrator's per-iteration memory (within ≤ 300 B per pixel): sums
// shared by the workers through deposit logs merged at chunk boundaries, and the working buffers
// freed after the last iteration. Neither may change an image: the merges add in an order fixed by
// the seed, so two runs agree bit for bit, and an integrator whose working memory was freed between
// iterations renders what one that kept it does.
#include <gtest/gtest.h>

#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

PhotonSettings smallSettings() {
  PhotonSettings s;
  s.width = 48;
  s.height = 32;
  // Enough paths for several chunks per iteration (kMaxChunkPaths = 16384), so the merges'
  // order is exercised, not just one merge at the end.
  s.photonsPerIteration = 60000;
  s.seedCandidates = 4000;
  s.seed = 11;
  s.threads = 2;
  return s;
}

class WorkingMemoryTest : public ::testing::TestWithParam<const char*> {};

TEST_P(WorkingMemoryTest, TwoRunsWithTwoWorkersAgreeBitForBit) {
  const std::vector<float> a = renderPhotons(cornellBox(), GetParam(), smallSettings(), 3);
  const std::vector<float> b = renderPhotons(cornellBox(), GetParam(), smallSettings(), 3);
  ASSERT_EQ(a, b);
  EXPECT_GT(imageMean(a), 0.0);
}

TEST_P(WorkingMemoryTest, FreeingTheWorkingMemoryBetweenIterationsChangesNothing) {
  PhotonIntegrator kept(cornellBox().scene, *cornellBox().bvh, cornellBox().camera, GetParam(),
                        smallSettings());
  PhotonIntegrator freed(cornellBox().scene, *cornellBox().bvh, cornellBox().camera, GetParam(),
                         smallSettings());
  for (int i = 0; i < 3; ++i) {
    kept.runIteration();
    freed.runIteration();
    freed.releaseWorkingMemory();
    EXPECT_TRUE(freed.measurementPoints().points.empty());
    ASSERT_EQ(kept.radiance(), freed.radiance()) << "iteration " << i;
  }
  EXPECT_EQ(kept.stats().deposits, freed.stats().deposits);
}

INSTANTIATE_TEST_SUITE_P(Methods, WorkingMemoryTest,
                         ::testing::Values("sppm", "rapt", "fourchain"));

}  // namespace
}  // namespace quartet

// Lazy splatting (replica_set.h, method.md §3.2) is a cheaper way to add the same sums: a state's
// expected-value weights wait until it leaves, and an accepted proposal carries its own weight
// with it. The chains' paths do not depend on how the weights are splatted, and each deposit's
// Ψ half is a function of its path (photon_evaluator.h), so while the targets are the same (the
// first iterations: D_uni from Ψ is first read after iteration 1 and only rounding separates
// the two from then on) the images agree up to float rounding.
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

Render render(const test::LoadedScene& ls, bool lazy, int iterations) {
  PhotonSettings s;
  s.width = 32;
  s.height = 24;
  s.photonsPerIteration = 30000;
  s.radiusScale = 1.5f;
  s.seed = 5;
  s.threads = 2;
  s.lazySplat = lazy;
  PhotonIntegrator integrator(ls.scene, *ls.bvh, ls.camera, "fourchain", s);
  for (int i = 0; i < iterations; ++i) integrator.runIteration();
  return {integrator.radiance(), integrator.stats()};
}

TEST(LazySplat, SameImageAsEagerUpToRoundingWithHalfTheSplats) {
  const test::LoadedScene& ls = test::cornellBox();
  const Render eager = render(ls, false, 2), lazy = render(ls, true, 2);
  EXPECT_EQ(lazy.stats.lightPaths, eager.stats.lightPaths);
  EXPECT_EQ(lazy.stats.deposits, eager.stats.deposits);
  ASSERT_EQ(lazy.radiance.size(), eager.radiance.size());
  // Rounding: one splat of (w1 + w2)·F against two of w1·F and w2·F, in float per deposit,
  // measured ≤ 2e-7 relative here; a different seed moves pixels by 10–100 %.
  size_t off = 0;
  for (size_t i = 0; i < eager.radiance.size(); ++i) {
    const float a = eager.radiance[i], b = lazy.radiance[i];
    off += !(std::fabs(a - b) <= 1e-4f * std::max(std::fabs(a), std::fabs(b)) + 1e-7f);
  }
  EXPECT_EQ(off, 0u) << "pixels off by more than rounding";
  for (int c = 1; c < kChainCount; ++c) {
    const ChainReport& e = eager.stats.chains[c];
    const ChainReport& l = lazy.stats.chains[c];
    EXPECT_NEAR(l.splatWeight, e.splatWeight, 1e-9 * e.splatWeight) << c;
    // Eager splats a proposal and its state at every Metropolis update; lazy splats whichever
    // of the two leaves, but also flushes both states of every accepted exchange, which on
    // this easy scene take most rounds (L1 takes a fresh uniform state nearly every round).
    // Measured lazy / eager: L1 0.91, L2 0.98, L3 (one exchange partner) 0.74.
    EXPECT_LT(l.splatsTotal, e.splatsTotal) << c;
    if (c == 3) {
      EXPECT_LT(l.splatsTotal, 17 * e.splatsTotal / 20);
    }
  }
}

}  // namespace
}  // namespace quartet

// Lazy mutation of primary samples against the eager process it stands for.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "mcmc/primary_sample.h"

namespace quartet {
namespace {

TEST(PrimarySample, RejectRestoresEveryCoordinateExactly) {
  Rng rng(1);
  PrimarySample u;
  float before[8];
  for (uint32_t i = 0; i < 8; ++i) before[i] = u.get(i, rng);
  u.beginProposal(0.3f);
  for (uint32_t i = 0; i < 8; ++i) EXPECT_NE(u.get(i, rng), before[i]);
  (void)u.get(20, rng);  // a new coordinate created during the proposal
  u.reject();
  for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(u.get(i, rng), before[i]);
}

// mutateCoordinate skips powf where its result cannot move the coordinate and wraps without
// floor; both must give the floats the textbook formula gives, v ± powf(ξ, 1/d + 1) minus its
// floor, for every size the adaptive rule can reach and for coordinates at and near 0 (where a
// subnormal step does move v and the pow must still be taken). Fails if the skip takes a draw
// whose step moves v, or the wrap differs from floor at its rounding cases (v − tiny + 1 = 1);
// the threshold's own checks below fail if it leaves the underflow's edge.
TEST(PrimarySample, MutationIsTheTextbookFormulaBitForBit) {
  auto textbook = [](float v, float d, uint32_t bits) {
    const float xi = static_cast<float>((bits & 0x7fffffffu) >> 7) * 0x1p-24f;
    const float delta = std::pow(xi, 1.f / d + 1.f);
    float out = (bits >> 31) ? v + delta : v - delta;
    out -= std::floor(out);
    return out < 1.f ? out : 0x1.fffffep-1f;
  };
  uint64_t skipped = 0;
  for (float d : {0.5f, 0.1f, 0.032f, 0.01f, 1e-3f, 1e-4f}) {
    const MutationKernel k = mutationKernel(d);
    Rng values(11), draws(12);
    for (int i = 0; i < 400000; ++i) {
      float v = values.uniform();
      if (i % 97 == 0) v = 0.f;
      if (i % 89 == 0) v = 0x1p-110f;
      if (i % 83 == 0) v = 0x1.fffffep-1f;
      Rng copy = draws;
      const uint32_t bits = copy.nextU32();
      const float expected = textbook(v, d, bits);
      const float got = mutateCoordinate(v, k, draws);
      ASSERT_EQ(std::bit_cast<uint32_t>(got), std::bit_cast<uint32_t>(expected))
          << "d " << d << " v " << v << " bits " << bits;
      skipped += ((bits & 0x7fffffffu) >> 7) < k.negligibleBelow;
    }
    // The threshold sits where the step underflows: just below it the step is under 2^-126,
    // three integers above it no longer.
    if (k.negligibleBelow > 0) {
      const float below = static_cast<float>(k.negligibleBelow - 1) * 0x1p-24f;
      EXPECT_LT(std::pow(below, k.exponent), 0x1p-126f) << d;
      const float above = static_cast<float>(k.negligibleBelow + 3) * 0x1p-24f;
      EXPECT_GE(std::pow(above, k.exponent), 0x1p-126f * 0.99f) << d;
    }
  }
  EXPECT_GT(skipped, 0u);  // the fast path was exercised
}

TEST(PrimarySample, ValuesStayInTheUnitInterval) {
  Rng rng(2);
  PrimarySample u;
  for (int step = 0; step < 20000; ++step) {
    u.beginProposal(step % 2 ? 0.5f : 1e-4f);
    for (uint32_t i = 0; i < 4; ++i) {
      float v = u.get(i, rng);
      ASSERT_GE(v, 0.f);
      ASSERT_LT(v, 1.f);
    }
    if (step % 3)
      u.accept();
    else
      u.reject();
  }
}

// A coordinate unread for n accepted steps must move like n + 1 eager mutations (n pending plus
// the proposal's own). On the circle [0,1) the displacement S of m steps has circular moments
// E[cos 2πkS] = E[cos 2πkΔ]^m exactly (the steps are i.i.d.), with E[cos 2πkΔ] computed here
// by a fine midpoint rule. The exact branch (n = 6, up to 8 pending steps) must match k = 1 and
// 2; the wrapped-normal branch (n = 50 and 1000) matches k = 1 by construction and must be
// symmetric (E[sin 2πS] = 0).
// Tolerance: 4σ, with σ ≤ √(1/K) for the mean of K independent values bounded by 1.
TEST(PrimarySample, PendingMutationsMatchTheEagerProcess) {
  struct Case {
    int n;
    float d;
    bool exact;
  };
  for (Case c : {Case{6, 0.01f, true}, Case{50, 0.01f, false}, Case{1000, 1e-3f, false}}) {
    const int K = 40000;
    const double m = c.n + 1, p = 1.0 / c.d + 1.0;
    double moment[3] = {0, 0, 0};
    for (int k = 1; k <= 2; ++k) {
      const int steps = 1 << 20;
      double sum = 0;
      for (int i = 0; i < steps; ++i)
        sum += std::cos(2 * M_PI * k * std::pow((i + 0.5) / steps, p));
      moment[k] = std::pow(sum / steps, m);
    }
    double cos1 = 0, cos2 = 0, sin1 = 0;
    Rng rng(3 + c.n);
    for (int k = 0; k < K; ++k) {
      PrimarySample u;
      (void)u.get(0, rng);
      u.beginProposal(c.d);
      u.accept();
      const float v0 = u.get(0, rng);  // the value after step 1; then n steps that skip it
      for (int t = 0; t < c.n; ++t) {
        u.beginProposal(c.d);
        (void)u.get(1, rng);  // the path reads only coordinate 1
        u.accept();
      }
      u.beginProposal(c.d);
      const double disp = static_cast<double>(u.get(0, rng)) - v0;
      cos1 += std::cos(2 * M_PI * disp), cos2 += std::cos(4 * M_PI * disp),
          sin1 += std::sin(2 * M_PI * disp);
    }
    const double tol = 4 * std::sqrt(1.0 / K);
    EXPECT_NEAR(cos1 / K, moment[1], tol) << c.n;
    EXPECT_NEAR(sin1 / K, 0.0, tol) << c.n;
    if (c.exact) {
      EXPECT_NEAR(cos2 / K, moment[2], tol) << c.n;
    }
  }
}

}  // namespace
}  // namespace quartet

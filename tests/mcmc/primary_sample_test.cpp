// Lazy mutation of primary samples against the eager process it stands for.
#include <gtest/gtest.h>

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

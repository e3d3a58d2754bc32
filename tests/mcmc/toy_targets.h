#pragma once
// A toy target family on u ∈ [0,1)², no rendering: chain tests compare against closed forms.
//   V(u) = 1 on R = [0.2, 0.7) × [0, 1)             b_1 = ∫V = 0.5
//   S(u) = 1 + 4 u1                                 b_2 = ∫V·S = 0.5 · 3 = 1.5
//   D(u) = 1 + 9 u0²                                b_3 = ∫V·S·D = 3 · (0.5 + 3(0.7³ − 0.2³))
//   = 4.515 F(u) = V(u) · (u0 + u1)  into one of kBins bins by u0  ∫F = 0.5·0.45·... (see
//   kIntegralF)
#include <array>
#include <cmath>
#include <vector>

#include "mcmc/primary_sample.h"
#include "mcmc/targets.h"

namespace quartet::toy {

inline constexpr double kNorm[4] = {1.0, 0.5, 1.5, 4.515};
// ∫_R (u0 + u1) du = ∫_{0.2}^{0.7} u0 du0 + 0.5 · ½ = 0.225 + 0.25
inline constexpr double kIntegralF = 0.475;

inline bool inR(double u0) {
  return u0 >= 0.2 && u0 < 0.7;
}
inline TargetValues targets(double u0, double u1) {
  TargetValues t;
  const double v = inR(u0) ? 1.0 : 0.0;
  t.t = {1.0, v, v * (1 + 4 * u1), v * (1 + 4 * u1) * (1 + 9 * u0 * u0)};
  return t;
}

struct Evaluator {
  struct Record {
    double u0 = 0, u1 = 0;
  };
  std::array<double, kChainCount> phi{};  // Σ weight · F per chain
  std::array<double, kChainCount> psi{};  // Σ densityWeight · V per chain (the Ψ of method.md §3.1)
  uint64_t evaluations = 0;

  TargetValues evaluate(PrimarySample& u, Rng& rng, Record* out) {
    ++evaluations;
    out->u0 = u.get(0, rng);
    out->u1 = u.get(1, rng);
    return targets(out->u0, out->u1);
  }
  void splat(const Record& r, int chain, double weight, double densityWeight) {
    phi[chain] += weight * (inR(r.u0) ? r.u0 + r.u1 : 0.0);
    psi[chain] += densityWeight * (inR(r.u0) ? 1.0 : 0.0);
  }
};

}  // namespace quartet::toy

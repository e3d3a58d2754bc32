#pragma once
// MIS weights between the chains (seed Alg. 5): chain c samples X with density
// p_c(X) = T_c(X)/b_c, and draws N_c samples, so P_c = N_c·T_c/b_c^(p) with last iteration's
// normalizations. The weights sum to one whatever b^(p) is, so the approximation adds no bias
// (seed, after Alg. 5).
#include <array>

#include "mcmc/targets.h"

namespace quartet {

enum class MisHeuristic : uint8_t { Power, Balance, Off };

struct ChainMisContext {
  std::array<double, kChainCount> samples{};       // N_c planned this iteration (0: chain off)
  std::array<double, kChainCount> previousNorm{};  // b_c^(p); ≤ 0 means unknown → chain left out
  MisHeuristic heuristic = MisHeuristic::Power;
};

// Weight of chain c's sample X among all chains that could have produced it. Chains whose
// sample count or previous normalization is zero do not take part. MisHeuristic::Off (the
// "fourchain-nomis" ablation) gives every chain that could have produced X the same weight,
// 1/K: still a partition of unity, since a contributing path is visible and so has T_c > 0 for
// every chain.
inline double chainMisWeight(const ChainMisContext& ctx, const TargetValues& x, int c) {
  if (ctx.heuristic == MisHeuristic::Off) {
    int k = 0;
    for (int i = 0; i < kChainCount; ++i) k += ctx.samples[i] > 0.0 && x.t[i] > 0.0;
    return k > 0 && x.t[c] > 0.0 ? 1.0 / k : 0.0;
  }
  double own = 0.0, sum = 0.0;
  for (int i = 0; i < kChainCount; ++i) {
    if (ctx.samples[i] <= 0.0 || !(ctx.previousNorm[i] > 0.0)) continue;
    double p = ctx.samples[i] * x.t[i] / ctx.previousNorm[i];
    if (ctx.heuristic == MisHeuristic::Power) p *= p;
    sum += p;
    if (i == c) own = p;
  }
  // own > 0 whenever chain c produced X (T_c(X) > 0), so sum ≥ own > 0; guard regardless.
  return sum > 0.0 && own > 0.0 ? own / sum : 0.0;
}

}  // namespace quartet

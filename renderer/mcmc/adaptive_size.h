#pragma once
// Adaptive mutation size per chain by Robbins–Monro stochastic approximation (method.md §4,
// after RAPT, Hachisuka & Jensen 2011): d ← clamp(d + (A_n − A*)/n, d_min, d_max), with A_n the
// chain's running acceptance. The 1/n gain makes the adaptation diminish, which keeps the
// adapted chain ergodic for its target.
#include <algorithm>
#include <cstdint>

namespace quartet {

// The defaults every photon method starts from (ChainConfig, PhotonSettings). Target acceptance
// 0.5, as the seed paper's code: the 0.234 of optimal-scaling theory (method.md §4) measured 16%
// higher relMSE for rapt and fourchain alike on door-ajar.
inline constexpr float kDefaultTargetAcceptance = 0.5f;
inline constexpr float kDefaultMinMutation = 1e-4f, kDefaultMaxMutation = 0.5f,
                       kDefaultInitialMutation = 0.1f;

struct AdaptiveSize {
  float size = kDefaultInitialMutation;
  float target = kDefaultTargetAcceptance;
  float minSize = kDefaultMinMutation, maxSize = kDefaultMaxMutation;
  uint64_t proposals = 0, accepts = 0;

  void record(bool accepted) {
    ++proposals;
    accepts += accepted;
    const double running = static_cast<double>(accepts) / static_cast<double>(proposals);
    size =
        std::clamp(static_cast<float>(size + (running - target) / static_cast<double>(proposals)),
                   minSize, maxSize);
  }
  double acceptance() const { return proposals ? static_cast<double>(accepts) / proposals : 0.0; }
};

}  // namespace quartet

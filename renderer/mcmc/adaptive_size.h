#pragma once
// Adaptive mutation size per chain by Robbins–Monro stochastic approximation (method.md §4,
// after RAPT, Hachisuka & Jensen 2011): d ← clamp(d + (A_n − A*)/n, d_min, d_max), with A_n the
// chain's running acceptance. The 1/n gain makes the adaptation diminish, which keeps the
// adapted chain ergodic for its target.
#include <algorithm>
#include <cstdint>

namespace quartet {

struct AdaptiveSize {
  float size = 0.1f;
  float target = 0.234f;
  float minSize = 1e-4f, maxSize = 0.5f;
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

#pragma once
// A light sub-path's primary sample vector u ∈ [0,1)^∞ (Kelemen et al. 2002) with lazy
// small-step mutations (method.md §4). Coordinates are created on first read, uniformly; a
// coordinate left unread for n accepted steps receives its n pending mutations when it is next
// read, so a proposal costs only the coordinates its path actually reads.
//
// Why this is exact: an unread coordinate does not affect any target, so its n symmetric
// random-walk steps are all accepted in the chain's law; applying them at read time gives the
// same distribution. A rejected proposal restores every coordinate it touched and does not
// count as a step.
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sampling/rng.h"

namespace quartet {

// Kelemen mutation as RAPT uses it (Hachisuka & Jensen 2011): v' = v ± ξ^(1/d + 1), sign ½/½,
// wrapped into [0,1). Larger d gives larger steps; d is a chain's adaptive mutation size.
// One 32-bit draw gives both the sign (top bit) and ξ (the next 24 bits): the mutation is the
// hot inner step of every chain update, so what depends on d alone is computed once per
// proposal (MutationKernel).
struct MutationKernel {
  float exponent = 0.f;  // 1/d + 1
  // ξ's 24-bit integers below this give ξ^exponent < 2^-126, a subnormal or zero step. powf
  // takes its slow path there (4-5x its normal cost: at d = 0.01 four in ten draws, at
  // d = 0.03, L2's usual size, one in sixteen), and the step cannot move a coordinate
  // v ≥ 2^-100 anyway (half its ulp is ≥ 2^-124): v ± δ rounds back to v. Such draws return v
  // without the pow, bit for bit what the pow would have given.
  uint32_t negligibleBelow = 0;
};
inline MutationKernel mutationKernel(float d) {
  MutationKernel k;
  k.exponent = 1.f / d + 1.f;
  // (m 2^-24)^p < 2^-126  ⇔  m < 2^(24 − 126/p); two integers of margin for powf's rounding
  // (its result moves by p/m ≤ 6e-4 relative per integer step, its error is an ulp).
  const double m = std::floor(std::exp2(24.0 - 126.0 / double(k.exponent))) - 2.0;
  k.negligibleBelow = m > 0.0 ? static_cast<uint32_t>(m) : 0u;
  return k;
}
inline float mutateCoordinate(float v, const MutationKernel& k, Rng& rng) {
  const uint32_t bits = rng.nextU32();
  const uint32_t m = (bits & 0x7fffffffu) >> 7;
  if (m < k.negligibleBelow && v >= 0x1p-100f) return v;
  const float delta = std::pow(static_cast<float>(m) * 0x1p-24f, k.exponent);
  // v − δ is v + (−δ) exactly: the sign comes from the top bit without a branch on it.
  const float out =
      v + std::bit_cast<float>(std::bit_cast<uint32_t>(delta) ^ (~bits & 0x80000000u));
  // out − floor(out) for out in [−1, 2], without floor's call on baseline x86-64: the same
  // subtractions of exact integers, so the same floats.
  const float wrapped = out < 0.f ? out + 1.f : out - (out >= 2.f ? 2.f : out >= 1.f ? 1.f : 0.f);
  // Rounding can give exactly 1 (v − tiny + 1): fold it below 1.
  return wrapped < 1.f ? wrapped : 0x1.fffffep-1f;
}

class PrimarySample {
 public:
  // A fresh uniform vector: every coordinate is created uniform on first read (L0's large step).
  void resetUniform() {
    coords_.clear();
    touched_.clear();
    step_ = 0;
    proposing_ = false;
  }

  // Starts a small-step proposal with mutation size d. Reads until accept()/reject() see Y.
  void beginProposal(float d) {
    touched_.clear();
    ++step_;
    if (d != size_) {
      size_ = d;
      kernel_ = mutationKernel(d);
    }
    proposing_ = true;
  }
  void accept() {
    touched_.clear();
    proposing_ = false;
  }
  void reject() {
    for (uint32_t i : touched_) {
      coords_[i].value = coords_[i].backup;
      coords_[i].lastStep = coords_[i].backupStep;
    }
    touched_.clear();
    --step_;
    proposing_ = false;
  }

  // Coordinate i as seen by the current state (or by the proposal, between begin and accept).
  float get(uint32_t i, Rng& rng) {
    // A new coordinate is an unobserved uniform value of the current state X; a proposal then
    // mutates it like any other.
    const uint64_t stateStep = proposing_ ? step_ - 1 : step_;
    while (coords_.size() <= i) {
      const float u = rng.uniform();
      coords_.push_back(Coord{u, u, stateStep, stateStep});
    }
    Coord& c = coords_[i];
    if (c.lastStep < step_) {
      c.backup = c.value;
      c.backupStep = c.lastStep;
      // Steps before the current proposal were accepted moves of an unread coordinate; the
      // current one is the proposal's own mutation, undone by reject().
      c.value = applyMutations(c.value, step_ - c.lastStep, rng);
      c.lastStep = step_;
      if (proposing_) touched_.push_back(i);
    }
    return c.value;
  }

  size_t size() const { return coords_.size(); }
  uint64_t steps() const { return step_; }

 private:
  // n steps of the mutation. Only the sum of the steps modulo 1 matters, and past kExactSteps it
  // is drawn as a wrapped normal whose first circular moment E[cos 2πS] = E[cos 2πΔ]^n equals
  // the exact one, so a coordinate unread for a million steps costs O(1), not a million
  // mutations. kExactSteps is small: deep bounce coordinates go unread for many steps (Russian
  // roulette ends most paths early), and with 256 exact steps the pending mutations' pow() calls
  // were 18% of a fourchain render's time (perf, door-ajar). The raw variance
  // n·E[Δ²] would be wrong here: Δ = ξ^(1/d+1) is heavy-tailed and steps near 1 barely move a point
  // on the circle. Any symmetric kernel keeps Metropolis– Hastings exact, so the approximation
  // changes the proposal, never the target.
  float applyMutations(float v, uint64_t n, Rng& rng) const {
    constexpr uint64_t kExactSteps = 8;
    if (n <= kExactSteps) {
      for (uint64_t k = 0; k < n; ++k) v = mutateCoordinate(v, kernel_, rng);
      return v;
    }
    return wrappedNormalMutations(v, n, rng);
  }
  // Out of line: rare next to the exact branch, and its log, sqrt and cos would bloat get().
  [[gnu::noinline]] float wrappedNormalMutations(float v, uint64_t n, Rng& rng) const {
    const double logMoment = static_cast<double>(n) * logFirstMoment();
    if (logMoment < -30.0) return rng.uniform();  // indistinguishable from uniform on the circle
    const double sigma =
        std::sqrt(-logMoment) / (kTwoPi / std::sqrt(2.0));  // e^(−2π²σ²) = E[cos 2πΔ]^n
    const double u1 = 1.0 - rng.uniformDouble(), u2 = rng.uniformDouble();  // Box–Muller
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
    double out = v + sigma * z;
    out -= std::floor(out);
    return out < 1.0 ? static_cast<float>(out) : 0x1.fffffep-1f;
  }

  static constexpr double kTwoPi = 6.283185307179586;

  // log E[cos 2πΔ] for the current mutation size, recomputed only when the size has moved by
  // more than 2% since (the adaptive size drifts by tiny steps, and the moment only shapes the
  // proposal of long-unread coordinates, never the target).
  double logFirstMoment() const {
    if (std::fabs(size_ - momentSize_) <= 0.02f * momentSize_) return logMoment_;
    // 1 − E[cos 2πΔ] with ξ = e^(−y/p): (1/p) ∫₀^∞ (1 − cos 2πe^(−y)) e^(−y/p) dy. The integrand
    // is smooth and decays like e^(−2y), so a midpoint rule on [0, 20] is accurate for any d,
    // where one in ξ would miss the steep part near ξ = 1 for small d.
    constexpr int kQuadrature = 200;
    constexpr double kRange = 20.0, kH = kRange / kQuadrature;
    const double p = 1.0 / size_ + 1.0;
    double oneMinusC1 = 0.0;
    for (int i = 0; i < kQuadrature; ++i) {
      const double y = (i + 0.5) * kH;
      oneMinusC1 += (1.0 - std::cos(kTwoPi * std::exp(-y))) * std::exp(-y / p);
    }
    oneMinusC1 *= kH / p;
    momentSize_ = size_;
    logMoment_ = std::log1p(-std::min(oneMinusC1, 1.0 - 1e-300));
    return logMoment_;
  }

  struct Coord {
    float value;
    float backup;
    uint64_t lastStep;    // the step whose value this is
    uint64_t backupStep;  // lastStep before the current proposal touched it
  };
  std::vector<Coord> coords_;
  std::vector<uint32_t> touched_;
  uint64_t step_ = 0;
  float size_ = 0.1f;
  MutationKernel kernel_ = mutationKernel(0.1f);
  bool proposing_ = false;
  mutable float momentSize_ = -1.f;  // the size logMoment_ was computed for
  mutable double logMoment_ = 0.0;
};

}  // namespace quartet

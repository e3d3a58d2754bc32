#pragma once
// Per-chain and per-exchange counters of one replica set, merged across sets at the end of
// an iteration (plain sums, like Tungsten's per-thread trackers).
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

#include "mcmc/targets.h"

namespace quartet {

struct ChainCounters {
  uint64_t proposals = 0;
  uint64_t accepts = 0;
  uint64_t samples = 0;      // updates made from a valid state (count towards N_c)
  uint64_t staleSteps = 0;   // updates from a state with T_c = 0 (method.md §7.2): no sample
  double splatWeight = 0.0;  // expected-value weight splatted (Σ a + Σ (1 − a))
  uint64_t splats = 0;       // records splatted: ~2 per update eager, ~1 lazy
  double normAccum = 0.0;    // Σ T_c(X_{c−1}) / T_{c−1}(X_{c−1}) (seed Alg. 4), for c ≥ 1
  uint64_t normSamples = 0;  // number of terms in normAccum
  // Range of the chain MIS weights applied to splats (seed Alg. 5), and how many fell outside
  // [0, 1] or were NaN: a partition of unity can do neither (tests/hard checks it).
  double misWeightMin = std::numeric_limits<double>::infinity();
  double misWeightMax = -std::numeric_limits<double>::infinity();
  uint64_t misWeightsOutOfRange = 0;

  void recordMisWeight(double w) {
    misWeightMin = std::min(misWeightMin, w);
    misWeightMax = std::max(misWeightMax, w);
    misWeightsOutOfRange += !(w >= 0.0 && w <= 1.0);
  }
  void merge(const ChainCounters& o) {
    proposals += o.proposals, accepts += o.accepts, samples += o.samples;
    staleSteps += o.staleSteps, splatWeight += o.splatWeight, splats += o.splats;
    normAccum += o.normAccum, normSamples += o.normSamples;
    misWeightMin = std::min(misWeightMin, o.misWeightMin);
    misWeightMax = std::max(misWeightMax, o.misWeightMax);
    misWeightsOutOfRange += o.misWeightsOutOfRange;
  }
};

struct ExchangeCounters {
  uint64_t attempts = 0;
  uint64_t accepts = 0;
  void merge(const ExchangeCounters& o) { attempts += o.attempts, accepts += o.accepts; }
};

struct ReplicaCounters {
  std::array<ChainCounters, kChainCount> chain{};
  std::array<ExchangeCounters, kChainCount>
      exchange{};  // exchange[c]: between c and the next enabled chain
  void merge(const ReplicaCounters& o) {
    for (int c = 0; c < kChainCount; ++c)
      chain[c].merge(o.chain[c]), exchange[c].merge(o.exchange[c]);
  }
};

}  // namespace quartet

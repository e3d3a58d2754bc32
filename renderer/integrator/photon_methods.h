#pragma once
// The photon methods Quartet compares, all built from the same parts (method.md §6): which
// chains run and how their samples are weighted. Every method shares the camera pass, the
// radius schedule and the direct-light mode.
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mcmc/chain_mis.h"
#include "mcmc/targets.h"

namespace quartet {

struct PhotonMethod {
  std::string_view name;
  std::array<bool, kChainCount> chains;  // L0 always runs
  std::array<bool, kChainCount> splats;  // chains whose samples reach the image (MIS among them)
  MisHeuristic mis;                      // the method's default (--mis overrides)
  std::string_view description;
};

inline constexpr PhotonMethod kPhotonMethods[] = {
    {"sppm",
     {true, false, false, false},
     {true, false, false, false},
     MisHeuristic::Power,
     "uniform SPPM: L0 only, every light path splatted"},
    // RAPT splats only the visibility chain's state, scaled by b_1 (method.md §5–6); L0 serves
    // the normalization and the exchange.
    {"rapt",
     {true, true, false, false},
     {false, true, false, false},
     MisHeuristic::Power,
     "RAPT: L0 + visibility chain L1 (Hachisuka & Jensen 2011)"},
    // Balance heuristic by default: the seed's Alg. 5 writes the power heuristic, its authors'
    // code defaults to balance, and balance measured 15% lower relMSE on door-ajar;
    // --mis power gives Alg. 5 as written.
    {"fourchain",
     {true, true, true, true},
     {true, true, true, true},
     MisHeuristic::Balance,
     "the seed: L0-L3 replica exchange with chain MIS"},
    {"l0l3",
     {true, false, false, true},
     {true, false, false, true},
     MisHeuristic::Balance,
     "ablation: L0 + L3"},
    {"l0l1l3",
     {true, true, false, true},
     {true, true, false, true},
     MisHeuristic::Balance,
     "ablation: L0, L1, L3"},
    {"fourchain-nomis",
     {true, true, true, true},
     {true, true, true, true},
     MisHeuristic::Off,
     "ablation: four chains, equal weights instead of MIS"},
};

// Light paths one round of seed Alg. 1 traces: L0's fresh path, then one middle chain's
// proposal (when there is a middle chain) and the last chain's proposal.
inline int tracedPathsPerRound(const PhotonMethod& m) {
  int chains = 1;
  for (int c = 1; c < kChainCount; ++c) chains += m.chains[c];
  return chains >= 3 ? 3 : chains;
}

// Rounds of seed Alg. 1 that trace M light paths (at least one).
inline uint64_t roundsPerIteration(const PhotonMethod& m, uint64_t tracedPaths) {
  const uint64_t per = static_cast<uint64_t>(tracedPathsPerRound(m));
  return std::max<uint64_t>(1, (tracedPaths + per / 2) / per);
}

inline const PhotonMethod* findPhotonMethod(std::string_view name) {
  for (const PhotonMethod& m : kPhotonMethods)
    if (m.name == name) return &m;
  return nullptr;
}

inline constexpr const char* kChainNames[kChainCount] = {
    "L0 uniform", "L1 visibility", "L2 inverse kernel size", "L3 spatial target"};
inline constexpr const char* kChainTargets[kChainCount] = {"1", "V", "V*S", "V*S*D"};

}  // namespace quartet

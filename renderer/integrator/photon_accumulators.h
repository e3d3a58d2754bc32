#pragma once
// One iteration's per-pixel photon sums (Φ_c per chain, Ψ's two halves, the splat and photon
// counts M_j), shared by every worker, and the per-worker logs that feed them.
//
// Why logs (issue 11: ≤ 300 B per pixel): a dense set of sums per worker costs ~88 B per pixel
// per worker, more than the whole budget at two workers. A worker instead appends what it would
// have added to a log whose size follows the light paths traced, not the image. The light pass
// stops at chunk boundaries that depend only on the seed and the settings (photon_integrator.cpp)
// and merges the logs there, worker by worker in a fixed order, so every pixel's float sums are
// added in the same order on every run with the same thread count: the result stays reproducible
// (the chains' next targets read Ψ, so a rounding difference would change their paths).
//
// The logs are binned by pixel range, so the merge runs in parallel over bins with each pixel
// owned by one task.
#include <tbb/task_arena.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "math/vec.h"
#include "mcmc/chain_mis.h"

namespace quartet {

// Chains L0–L2 feed Ψ, the uniform-equivalent deposit density behind D_uni (method.md §3.1:
// L3 never feeds its own target).
inline constexpr int kDensityChains = 3;

struct PhotonAccumulators {
  // Φ_c: Σ weight · F over chain c's splats; empty for chains that do not splat.
  std::array<std::vector<vec3>, kChainCount> phi;
  // Ψ_c per half (density MIS weight per deposit); empty unless D_uni is estimated.
  std::array<std::array<std::vector<float>, 2>, kDensityChains> psi;
  std::vector<uint32_t> splats;   // deposits splatted into Ψ (with psi)
  std::vector<uint32_t> photons;  // M_j: distinct counted light paths that deposited at j

  // Sizes the buffers for `pixels`; fluxChains[c]: Φ_c is kept; density: Ψ and the splats are.
  void allocate(size_t pixels, const std::array<bool, kChainCount>& fluxChains, bool density);
  void clear(tbb::task_arena& arena);
  bool density() const { return !splats.empty(); }
};

// What one splat of one deposit adds (PhotonEvaluator::splat): 24 bytes.
struct LoggedDeposit {
  uint32_t pixel;
  uint8_t chain;
  uint8_t half;   // Ψ half, when density
  uint8_t flags;  // kFlux | kDensity
  uint8_t unused = 0;
  vec3 flux;      // weight · F_j
  float density;  // density weight
  static constexpr uint8_t kFlux = 1, kDensity = 2;
};

class DepositLog {
 public:
  explicit DepositLog(size_t pixels);

  void addDeposit(const LoggedDeposit& d) { bins_[d.pixel >> binShift_].deposits.push_back(d); }
  void addPhoton(uint32_t pixel) { bins_[pixel >> binShift_].photons.push_back(pixel); }
  // Entries held (deposits and photon counts), for the chunk sizing.
  size_t entries() const;
  void clear();

 private:
  friend void mergeDepositLogs(tbb::task_arena&, std::span<DepositLog* const>, PhotonAccumulators*);
  struct Bin {
    std::vector<LoggedDeposit> deposits;
    std::vector<uint32_t> photons;
  };
  int binShift_ = 0;
  std::vector<Bin> bins_;
};

// Adds every log to *acc, bins in parallel, logs in the order given within a bin; then clears
// the logs (keeping their capacity for the next chunk).
void mergeDepositLogs(tbb::task_arena& arena, std::span<DepositLog* const> logs,
                      PhotonAccumulators* acc);

}  // namespace quartet

#pragma once
// One iteration's per-pixel photon sums (Φ_c per chain, Ψ's two halves, the splat and photon
// counts M_j), shared by every replica unit, and the per-unit logs that feed them.
//
// Why logs (the budget is ≤ 300 B per pixel): a dense set of sums per thread costs ~88 B per pixel
// per thread, more than the whole budget at two threads. A unit instead appends what it would
// have added to a log whose size follows the light paths traced, not the image. The light pass
// stops at chunk boundaries that depend only on the seed and the settings (photon_integrator.cpp)
// and merges the logs there, unit by unit in a fixed order, so every pixel's float sums are
// added in the same order on every run with the same thread count: the result stays reproducible
// (the chains' next targets read Ψ, so a rounding difference would change their paths).
//
// The logs are binned by pixel range (and the density entries by cluster-node range), so the
// merge runs in parallel over bins with each pixel and node owned by one task.
#include <tbb/task_arena.h>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "math/overwrite_allocator.h"
#include "math/vec.h"
#include "mcmc/chain_mis.h"

namespace quartet {

// Chains L0–L2 feed Ψ, the uniform-equivalent deposit density behind D_uni (method.md §3.1:
// L3 never feeds its own target).
inline constexpr int kDensityChains = 3;

// The sums are sized by allocate without initialisation and zeroed by clear, in parallel,
// before every use (math/overwrite_allocator.h: a fresh array's pages are first touched on
// every worker, not all on the allocating thread).
struct PhotonAccumulators {
  // Φ_c: Σ weight · F over chain c's splats; empty for chains that do not splat.
  std::array<OverwriteVector<vec3>, kChainCount> phi;
  OverwriteVector<uint32_t> photons;  // M_j: distinct counted light paths that deposited at j
  // Ψ_c per half (density MIS weight per deposit) and the splat count, summed per density
  // cluster leaf (indexed by node, DensityClusters::leaves), not per pixel: D_uni only ever reads
  // them per cluster, and a leaf holds several points (less memory than per-pixel sums). Empty
  // unless D_uni is estimated. leafOf: this iteration's leaf of each pixel (−1: none).
  std::array<std::array<OverwriteVector<float>, 2>, kDensityChains> psi;
  OverwriteVector<uint64_t> splats;
  std::span<const int32_t> leafOf;

  // Sizes the per-pixel buffers (their values undefined until clear); fluxChains[c]: Φ_c is
  // kept.
  void allocate(size_t pixels, const std::array<bool, kChainCount>& fluxChains);
  // Sizes the per-node buffers (once the clusters are built).
  void allocateDensity(size_t nodes);
  void clear(tbb::task_arena& arena);
  bool density() const { return !splats.empty(); }
};

// What one splat of one deposit adds to Φ (PhotonEvaluator::splat): 20 bytes (photon counts
// are logged as 4-byte pixel indices).
struct LoggedFlux {
  uint32_t pixel;
  uint32_t chain;
  vec3 flux;  // weight · F_j
};

// What it adds to Ψ: 12 bytes.
struct LoggedDensity {
  uint32_t node;  // the pixel's density leaf
  uint8_t chain;
  uint8_t half;
  uint16_t unused = 0;
  float weight;  // density MIS weight
};

class DepositLog {
 public:
  explicit DepositLog(size_t pixels);
  // The node range of the density entries (DensityClusters::nodeCount).
  void setNodes(size_t nodes);

  void addFlux(const LoggedFlux& d) { bins_[d.pixel >> pixelShift_].flux.push_back(d); }
  void addDensity(const LoggedDensity& d) { bins_[d.node >> nodeShift_].density.push_back(d); }
  void addPhoton(uint32_t pixel) { bins_[pixel >> pixelShift_].photons.push_back(pixel); }
  // Entries held, for the chunk sizing.
  size_t entries() const;
  void clear();
  void release();  // clear() and free the bins' capacity
  // Frees the bins that grew beyond maxEntriesPerBin (a chunk whose deposits crowded into one
  // pixel range), so the capacity kept between chunks stays near one chunk's worth.
  void trim(size_t maxEntriesPerBin);

 private:
  friend void mergeDepositLogs(tbb::task_arena&, std::span<DepositLog* const>, PhotonAccumulators*);
  struct Bin {
    std::vector<LoggedFlux> flux;
    std::vector<LoggedDensity> density;
    std::vector<uint32_t> photons;
  };
  int pixelShift_ = 0, nodeShift_ = 0;
  std::vector<Bin> bins_;
};

// Adds every log to *acc, bins in parallel, logs in the order given within a bin; then clears
// the logs (keeping their capacity for the next chunk).
void mergeDepositLogs(tbb::task_arena& arena, std::span<DepositLog* const> logs,
                      PhotonAccumulators* acc);

}  // namespace quartet

#include "integrator/photon_accumulators.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>

namespace quartet {
namespace {

// Bins per log: enough for both cores' merge to balance, few enough that a worker's appends
// stay in a handful of cache lines.
constexpr size_t kTargetBins = 64;

template <class T>
void fillParallel(tbb::task_arena& arena, std::vector<T>& v, T value) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, v.size(), 1 << 16),
                      [&](const tbb::blocked_range<size_t>& r) {
                        std::fill(v.begin() + r.begin(), v.begin() + r.end(), value);
                      });
  });
}

}  // namespace

void PhotonAccumulators::allocate(size_t pixels, const std::array<bool, kChainCount>& fluxChains,
                                  bool density) {
  for (int c = 0; c < kChainCount; ++c) {
    if (fluxChains[c])
      phi[c].resize(pixels);
    else
      phi[c] = {};
  }
  for (auto& chain : psi)
    for (auto& half : chain) {
      if (density)
        half.resize(pixels);
      else
        half = {};
    }
  if (density)
    splats.resize(pixels);
  else
    splats = {};
  photons.resize(pixels);
}

void PhotonAccumulators::clear(tbb::task_arena& arena) {
  for (auto& p : phi) fillParallel(arena, p, vec3(0.f));
  for (auto& chain : psi)
    for (auto& half : chain) fillParallel(arena, half, 0.f);
  fillParallel(arena, splats, 0u);
  fillParallel(arena, photons, 0u);
}

DepositLog::DepositLog(size_t pixels) {
  const size_t perBin = std::max<size_t>(1, (pixels + kTargetBins - 1) / kTargetBins);
  binShift_ = std::bit_width(perBin - 1);  // 2^shift ≥ perBin
  bins_.resize(std::max<size_t>(1, ((pixels > 0 ? pixels - 1 : 0) >> binShift_) + 1));
}

size_t DepositLog::entries() const {
  size_t n = 0;
  for (const Bin& b : bins_) n += b.deposits.size() + b.photons.size();
  return n;
}

void DepositLog::clear() {
  for (Bin& b : bins_) {
    b.deposits.clear();
    b.photons.clear();
  }
}

void mergeDepositLogs(tbb::task_arena& arena, std::span<DepositLog* const> logs,
                      PhotonAccumulators* acc) {
  if (logs.empty()) return;
  const size_t bins = logs[0]->bins_.size();
  arena.execute([&] {
    tbb::parallel_for(size_t(0), bins, [&](size_t b) {
      for (DepositLog* log : logs) {
        DepositLog::Bin& bin = log->bins_[b];
        for (const LoggedDeposit& d : bin.deposits) {
          if (d.flags & LoggedDeposit::kFlux) acc->phi[d.chain][d.pixel] += d.flux;
          if (d.flags & LoggedDeposit::kDensity) {
            acc->psi[d.chain][d.half][d.pixel] += d.density;
            ++acc->splats[d.pixel];
          }
        }
        for (uint32_t j : bin.photons) ++acc->photons[j];
        bin.deposits.clear();
        bin.photons.clear();
      }
    });
  });
}

}  // namespace quartet

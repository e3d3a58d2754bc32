#include "integrator/photon_accumulators.h"

#include "metrics/cost_profile.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>

namespace quartet {
namespace {

// Bins per log: enough for the merge to balance over a few cores, few enough that a worker's
// appends (three streams per bin) stay within a few hundred cache lines.
constexpr size_t kTargetBins = 64;

template <class T>
void fillParallel(tbb::task_arena& arena, OverwriteVector<T>& v, T value) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, v.size(), 1 << 16),
                      [&](const tbb::blocked_range<size_t>& r) {
                        std::fill(v.begin() + r.begin(), v.begin() + r.end(), value);
                      });
  });
}

}  // namespace

void PhotonAccumulators::allocate(size_t pixels, const std::array<bool, kChainCount>& fluxChains) {
  for (int c = 0; c < kChainCount; ++c) {
    if (fluxChains[c])
      phi[c].resize(pixels);
    else
      releaseStorage(phi[c]);
  }
  photons.resize(pixels);
}

void PhotonAccumulators::allocateDensity(size_t nodes) {
  for (auto& chain : psi)
    for (auto& half : chain) half.resize(nodes);
  splats.resize(nodes);
}

void PhotonAccumulators::clear(tbb::task_arena& arena) {
  for (auto& p : phi) fillParallel(arena, p, vec3(0.f));
  for (auto& chain : psi)
    for (auto& half : chain) fillParallel(arena, half, 0.f);
  fillParallel(arena, splats, uint64_t{0});
  fillParallel(arena, photons, 0u);
}

namespace {
int shiftFor(size_t count) {
  const size_t perBin = std::max<size_t>(1, (count + kTargetBins - 1) / kTargetBins);
  return std::bit_width(perBin - 1);  // 2^shift ≥ perBin: at most kTargetBins bins
}
}  // namespace

DepositLog::DepositLog(size_t pixels) : pixelShift_(shiftFor(pixels)) {
  bins_.resize(kTargetBins);
}

void DepositLog::setNodes(size_t nodes) {
  nodeShift_ = shiftFor(nodes);
}

size_t DepositLog::entries() const {
  size_t n = 0;
  for (const Bin& b : bins_) n += b.flux.size() + b.density.size() + b.photons.size();
  return n;
}

void DepositLog::clear() {
  for (Bin& b : bins_) {
    b.flux.clear();
    b.density.clear();
    b.photons.clear();
  }
}

void DepositLog::release() {
  for (Bin& b : bins_) b = Bin{};
}

void DepositLog::trim(size_t maxEntriesPerBin) {
  for (Bin& b : bins_) {
    if (b.flux.capacity() > maxEntriesPerBin) releaseStorage(b.flux);
    if (b.density.capacity() > maxEntriesPerBin) releaseStorage(b.density);
    if (b.photons.capacity() > maxEntriesPerBin) releaseStorage(b.photons);
  }
}

void mergeDepositLogs(tbb::task_arena& arena, std::span<DepositLog* const> logs,
                      PhotonAccumulators* acc) {
  if (logs.empty()) return;
  arena.execute([&] {
    tbb::parallel_for(size_t(0), kTargetBins, [&](size_t b) {
      markCost(CostComponent::Merge);
      for (DepositLog* log : logs) {
        DepositLog::Bin& bin = log->bins_[b];
        for (const LoggedFlux& d : bin.flux) acc->phi[d.chain][d.pixel] += d.flux;
        for (const LoggedDensity& d : bin.density) {
          acc->psi[d.chain][d.half][d.node] += d.weight;
          ++acc->splats[d.node];
        }
        for (uint32_t j : bin.photons) ++acc->photons[j];
        bin.flux.clear();
        bin.density.clear();
        bin.photons.clear();
      }
    });
  });
}

}  // namespace quartet

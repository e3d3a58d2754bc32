#pragma once
// The path evaluator the replica sets run on (mcmc/replica_set.h): traces one light sub-path
// from its primary samples, finds its hit set G(X) against this iteration's measurement points
// in one pass, and returns all four targets T_0..T_3 (method.md §3.1) while recording the
// path's deposits F_j so that a state can be splatted again without retracing it.
//
// One evaluator per replica unit (photon_integrator.cpp; the probe: one per thread): what it
// splats goes to its own deposit log, merged into the shared per-pixel sums in a fixed order at
// chunk boundaries (integrator/photon_accumulators.h).
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "camera/measurement_points.h"
#include "gather/hash_grid.h"
#include "gather/photon_gather.h"
#include "integrator/photon_accumulators.h"
#include "mcmc/targets.h"
#include "photon/light_subpath.h"
#include "sampling/path_depth.h"
#include "sampling/rng.h"

namespace quartet {

// Read-only inputs shared by all units in one iteration.
struct PhotonPassContext {
  const Scene* scene = nullptr;
  const EmbreeBvh* bvh = nullptr;
  const MeasurementPoints* points = nullptr;
  const HashGrid* grid = nullptr;
  std::span<const float> importanceS;   // I_2(j) = σ_S(j)/mean (method.md §2.3)
  std::span<const float> importanceSD;  // I_3(j) = σ_S(j)σ_D(j)/mean
  int maxDepth = kDefaultMaxDepth;
  int minDepth = 2;  // k_min (minPhotonDepth)
  // The density leaf of each pixel (DensityClusters::leaves) when Ψ is kept (D_uni is
  // estimated: L3 runs), else empty.
  std::span<const int32_t> densityLeaf;
};

struct PhotonDeposit {
  uint32_t pixel;
  vec3 value;  // W_j f_j β_k (photon_gather.h photonContribution)
};

struct PhotonRecord {
  std::vector<PhotonDeposit> deposits;
  // Chooses the Ψ half of each deposit (PhotonEvaluator::splat): one key per traced path.
  uint64_t halfKey = 0;
};

struct PhotonPassCounters {
  uint64_t paths = 0;         // light sub-paths traced
  uint64_t visiblePaths = 0;  // with G(X) ≠ ∅
  uint64_t uniformPaths = 0;  // traced for L0 (fresh u)
  uint64_t uniformVisible = 0;
  uint64_t deposits = 0;
  uint64_t droppedNonFinite = 0;
  // Vertices y_0..y_k of the traced light sub-paths: the light pass's effort as the chunk sizing
  // and the automatic direct-light samples measure it (runLightPass, planDirectSamples; calibrated
  // on this count, which runs ahead of the rays by the paths that end on a surface).
  uint64_t vertices = 0;
  uint64_t rays = 0;  // closest-hit rays of the traced light sub-paths
  void merge(const PhotonPassCounters& o) {
    vertices += o.vertices, rays += o.rays;
    paths += o.paths, visiblePaths += o.visiblePaths, uniformPaths += o.uniformPaths;
    uniformVisible += o.uniformVisible, deposits += o.deposits,
        droppedNonFinite += o.droppedNonFinite;
  }
};

class PhotonEvaluator {
 public:
  using Record = PhotonRecord;

  explicit PhotonEvaluator(size_t pixels) : log_(pixels) {}

  // `iteration` restarts the record keys (splat), so they follow this iteration's own sequence
  // of paths: the radius probe borrows evaluators by thread slot, whichever thread ran which of
  // its streams, and must not leave its count in the keys.
  void beginIteration(const PhotonPassContext* ctx, uint64_t iteration = 0) {
    ctx_ = ctx;
    halfCounter_ = iteration << 40;
    log_.clear();
    counters_ = {};
  }
  // Units draw their deposits' halves from distinct streams (splat).
  void setHalfStream(uint64_t stream) { halfStream_ = mix64(stream) << 20; }
  // Light-pass paths count towards M_j; seeding and re-evaluation do not.
  void setCountingPhotons(bool on) { counting_ = on; }

  TargetValues evaluate(PrimarySample& u, Rng& rng, Record* out) {
    const PhotonPassContext& c = *ctx_;
    out->deposits.clear();
    out->halfKey = halfStream_ + ++halfCounter_;
    const bool fresh = u.steps() == 0;
    float maxS = 0.f, maxSD = 0.f;
    bool visible = false;
    int depositingVertices = 0;
    const LightSubpathLength length =
        traceLightSubpath(*c.scene, *c.bvh, u, rng, c.maxDepth, [&](const LightVertex& v) {
          if (v.k < c.minDepth) return;
          const vec3 ng = v.hit->frontFace ? v.hit->ng : -v.hit->ng;  // facing y_{k−1}
          const size_t before = out->deposits.size();
          forEachHit(*c.grid, *c.points, v.hit->p, ng, v.k, c.maxDepth, [&](uint32_t j) {
            visible = true;  // V counts membership in G(X), whatever the BSDF value
            maxS = glm::max(maxS, c.importanceS[j]);
            maxSD = glm::max(maxSD, c.importanceSD[j]);
            const vec3 f = photonContribution(*c.points, j, v.wi, v.beta);
            if (!isFinite(f) || f.x < 0.f || f.y < 0.f || f.z < 0.f) {
              ++counters_.droppedNonFinite;  // method.md §7.5: counted, never splatted
              return;
            }
            out->deposits.push_back({j, f});
          });
          depositingVertices += out->deposits.size() > before;
        });
    counters_.vertices += 1 + length.hits;
    counters_.rays += length.rays;
    markCost(CostComponent::Targets);
    if (counting_) countPhotons(*out, depositingVertices);
    ++counters_.paths;
    counters_.visiblePaths += visible;
    if (fresh && counting_) {
      ++counters_.uniformPaths;
      counters_.uniformVisible += visible;
    }
    counters_.deposits += out->deposits.size();
    TargetValues t;
    // seed Table II: T_0 = 1, T_1 = V, T_2 = V·S, T_3 = V·S·D (method.md §3.1: max over G(X)).
    t.t = {1.0, visible ? 1.0 : 0.0, visible ? double(maxS) : 0.0, visible ? double(maxSD) : 0.0};
    return t;
  }

  // Φ_c += weight · F. Chains L0–L2 also count deposits into Ψ_c with their density MIS weight
  // (replica_set.h): scaled by b_c/N_c at the end of the iteration it is the uniform-equivalent
  // deposit density behind D_uni (method.md §3.1: L3 never feeds its own target). Each deposit
  // goes to one of two halves at random, for the clusters' agreement test. Logged, added to the
  // shared sums at the next chunk boundary (photon_accumulators.h).
  //
  // A deposit's half is a function of its path and its index (the record's key), not a fresh
  // draw per splat: every splat of one state sends a deposit's weight to the same half, so the
  // halves are the two halves of the *samples*, as the agreement test means (a state splatted
  // five times no longer lands in both and makes them look alike), and eager and lazy
  // splatting put the same weight in the same half.
  void splat(const Record& r, int chain, double weight, double densityWeight) {
    markCost(CostComponent::MisSplat);
    if (weight > 0.0) {
      LoggedFlux e{};
      e.chain = static_cast<uint32_t>(chain);
      const float w = static_cast<float>(weight);
      for (const PhotonDeposit& d : r.deposits) {
        e.pixel = d.pixel;
        e.flux = d.value * w;
        log_.addFlux(e);
      }
    }
    if (chain < kDensityChains && densityWeight > 0.0 && !ctx_->densityLeaf.empty()) {
      LoggedDensity e{};
      e.chain = static_cast<uint8_t>(chain);
      e.weight = static_cast<float>(densityWeight);
      uint64_t halves = 0;
      for (size_t i = 0; i < r.deposits.size(); ++i) {
        if ((i & 63) == 0) halves = mix64(r.halfKey * 0x9e3779b97f4a7c15ull + (i >> 6));
        const int32_t leaf = ctx_->densityLeaf[r.deposits[i].pixel];
        e.half = static_cast<uint8_t>(halves & 1u);
        halves >>= 1;
        if (leaf < 0) continue;  // not a clustered point (none receives photons)
        e.node = static_cast<uint32_t>(leaf);
        log_.addDensity(e);
      }
    }
  }
  static constexpr int kDensityChains = quartet::kDensityChains;

  DepositLog& log() { return log_; }
  const PhotonPassCounters& counters() const { return counters_; }

 private:
  // M_j counts light paths, not deposits: a pixel reached from two vertices of one path counts
  // once. Within one vertex the grid yields each point once, so only paths with deposits from
  // several vertices need the sort.
  void countPhotons(const Record& r, int depositingVertices) {
    if (depositingVertices <= 1) {
      for (const PhotonDeposit& d : r.deposits) log_.addPhoton(d.pixel);
      return;
    }
    pixelScratch_.clear();
    for (const PhotonDeposit& d : r.deposits) pixelScratch_.push_back(d.pixel);
    std::sort(pixelScratch_.begin(), pixelScratch_.end());
    const auto end = std::unique(pixelScratch_.begin(), pixelScratch_.end());
    for (auto it = pixelScratch_.begin(); it != end; ++it) log_.addPhoton(*it);
  }

  const PhotonPassContext* ctx_ = nullptr;
  DepositLog log_;
  std::vector<uint32_t> pixelScratch_;
  // Record keys: a per-unit stream (setHalfStream) plus a counter, hashed per 64 deposits
  // (splitmix64): independent of the chains' random streams, so they change no chain's path.
  uint64_t halfStream_ = 0, halfCounter_ = 0;
  bool counting_ = false;
  PhotonPassCounters counters_;
};

}  // namespace quartet

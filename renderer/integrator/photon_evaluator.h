#pragma once
// The path evaluator the replica sets run on (mcmc/replica_set.h): traces one light sub-path
// from its primary samples, finds its hit set G(X) against this iteration's measurement points
// in one pass, and returns all four targets T_0..T_3 (method.md §3.1) while recording the
// path's deposits F_j so that a state can be splatted again without retracing it.
//
// One evaluator per worker: its accumulators (Φ_c per pixel, Ψ for the density estimate, M_j)
// are private and reduced in a fixed order at the end of the iteration.
#include <array>
#include <span>
#include <vector>

#include "camera/measurement_points.h"
#include "gather/hash_grid.h"
#include "gather/photon_gather.h"
#include "integrator/path_depth.h"
#include "mcmc/targets.h"
#include "photon/light_subpath.h"

namespace quartet {

// Read-only inputs shared by all workers in one iteration.
struct PhotonPassContext {
  const Scene* scene = nullptr;
  const EmbreeBvh* bvh = nullptr;
  const MeasurementPoints* points = nullptr;
  const HashGrid* grid = nullptr;
  std::span<const float> radius;        // r_j
  std::span<const float> importanceS;   // I_2(j) = σ_S(j)/mean (method.md §2.3)
  std::span<const float> importanceSD;  // I_3(j) = σ_S(j)σ_D(j)/mean
  int maxDepth = kDefaultMaxDepth;
  int minDepth = 2;  // k_min (minPhotonDepth)
};

struct PhotonDeposit {
  uint32_t pixel;
  vec3 value;  // W_j f_j β_k (photon_gather.h photonContribution)
};

struct PhotonRecord {
  std::vector<PhotonDeposit> deposits;
};

struct PhotonPassCounters {
  uint64_t paths = 0;         // light sub-paths traced
  uint64_t visiblePaths = 0;  // with G(X) ≠ ∅
  uint64_t uniformPaths = 0;  // traced for L0 (fresh u)
  uint64_t uniformVisible = 0;
  uint64_t deposits = 0;
  uint64_t droppedNonFinite = 0;
  uint64_t rays = 0;  // intersection rays of the traced light sub-paths
  void merge(const PhotonPassCounters& o) {
    rays += o.rays;
    paths += o.paths, visiblePaths += o.visiblePaths, uniformPaths += o.uniformPaths;
    uniformVisible += o.uniformVisible, deposits += o.deposits,
        droppedNonFinite += o.droppedNonFinite;
  }
};

class PhotonEvaluator {
 public:
  using Record = PhotonRecord;

  explicit PhotonEvaluator(size_t pixels) {
    for (auto& p : phi_) p.assign(pixels, vec3(0.f));
    for (auto& c : psi_)
      for (auto& p : c) p.assign(pixels, 0.f);
    splats_.assign(pixels, 0);
    photons_.assign(pixels, 0);
    stamp_.assign(pixels, 0);
  }

  void beginIteration(const PhotonPassContext* ctx) {
    ctx_ = ctx;
    for (auto& p : phi_) std::fill(p.begin(), p.end(), vec3(0.f));
    for (auto& c : psi_)
      for (auto& p : c) std::fill(p.begin(), p.end(), 0.f);
    std::fill(splats_.begin(), splats_.end(), 0u);
    std::fill(photons_.begin(), photons_.end(), 0u);
    counters_ = {};
  }
  // Zeroes chain c's flux buffer Φ_c (after seeding splatted its preview into chain 0).
  void clearFlux(int c) { std::fill(phi_[c].begin(), phi_[c].end(), vec3(0.f)); }
  // Light-pass paths count towards M_j; seeding and re-evaluation do not.
  void setCountingPhotons(bool on) { counting_ = on; }

  TargetValues evaluate(PrimarySample& u, Rng& rng, Record* out) {
    const PhotonPassContext& c = *ctx_;
    out->deposits.clear();
    const bool fresh = u.steps() == 0;
    float maxS = 0.f, maxSD = 0.f;
    bool visible = false;
    ++pathId_;
    counters_.rays +=
        1 + traceLightSubpath(*c.scene, *c.bvh, u, rng, c.maxDepth, [&](const LightVertex& v) {
          if (v.k < c.minDepth) return;
          const vec3 ng = v.hit->frontFace ? v.hit->ng : -v.hit->ng;  // facing y_{k−1}
          forEachHit(*c.grid, *c.points, c.radius, v.hit->p, ng, v.k, c.maxDepth, [&](uint32_t j) {
            visible = true;  // V counts membership in G(X), whatever the BSDF value
            maxS = glm::max(maxS, c.importanceS[j]);
            maxSD = glm::max(maxSD, c.importanceSD[j]);
            const vec3 f = photonContribution(c.points->points[j], v.wi, v.beta);
            if (!isFinite(f) || f.x < 0.f || f.y < 0.f || f.z < 0.f) {
              ++counters_.droppedNonFinite;  // method.md §7.5: counted, never splatted
              return;
            }
            out->deposits.push_back({j, f});
            if (counting_ && stamp_[j] != pathId_) {
              stamp_[j] = pathId_;
              ++photons_[j];
            }
          });
        });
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
  // goes to one of two halves at random, for the clusters' agreement test.
  void splat(const Record& r, int chain, double weight, double densityWeight) {
    if (weight > 0.0) {
      std::vector<vec3>& phi = phi_[chain];
      const float w = static_cast<float>(weight);
      for (const PhotonDeposit& d : r.deposits) phi[d.pixel] += d.value * w;
    }
    if (chain < kDensityChains && densityWeight > 0.0) {
      auto& psi = psi_[chain];
      const float w = static_cast<float>(densityWeight);
      for (const PhotonDeposit& d : r.deposits) {
        psi[nextHalf()][d.pixel] += w;
        ++splats_[d.pixel];
      }
    }
  }
  static constexpr int kDensityChains = 3;

  const std::array<std::vector<vec3>, kChainCount>& phi() const { return phi_; }
  // psi()[c][h][j]: chain c's Ψ at pixel j, half h; splats()[j]: deposits splatted into Ψ.
  const std::array<std::array<std::vector<float>, 2>, kDensityChains>& psi() const { return psi_; }
  const std::vector<uint32_t>& splats() const { return splats_; }
  const std::vector<uint32_t>& photons() const { return photons_; }
  const PhotonPassCounters& counters() const { return counters_; }

 private:
  const PhotonPassContext* ctx_ = nullptr;
  // Float: one iteration's sums (issue 11's ≤ 300 B per pixel; per worker, 72 B less than
  // double). The per-iteration totals are merged into doubles (photon_integrator.cpp), where the
  // film's rescaling over thousands of iterations needs them.
  std::array<std::vector<vec3>, kChainCount> phi_;
  // One random bit per deposit from a 64-bit word (splitmix64 of a counter): cheap, and
  // independent of the chains' random streams so it cannot change any chain's path.
  int nextHalf() {
    if (halfBitsLeft_ == 0) {
      uint64_t z = (halfCounter_ += 0x9e3779b97f4a7c15ull);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      halfBits_ = z ^ (z >> 31);
      halfBitsLeft_ = 64;
    }
    --halfBitsLeft_;
    const int h = static_cast<int>(halfBits_ & 1u);
    halfBits_ >>= 1;
    return h;
  }

  std::array<std::array<std::vector<float>, 2>, kDensityChains> psi_;
  std::vector<uint32_t> splats_;
  uint64_t halfBits_ = 0, halfCounter_ = 0;
  int halfBitsLeft_ = 0;
  std::vector<uint32_t> photons_;
  std::vector<uint64_t> stamp_;
  uint64_t pathId_ = 0;
  bool counting_ = false;
  PhotonPassCounters counters_;
};

}  // namespace quartet

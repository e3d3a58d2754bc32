#pragma once
// Progressive photon mapping driven by replica-exchange Metropolis chains: one iteration is
// method.md §2 steps 1–8 — camera pass, hash grid, per-point importances, re-evaluation of the
// chains' states, M rounds of seed Algorithm 1 per replica set, normalizations (seed Alg. 4),
// the b_c/N_c scaling (seed Eq. 2), the SPPM update and the D_uni estimate. Uniform SPPM and RAPT
// are the same loop with chains switched off (photon_methods.h).
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "camera/measurement_points.h"
#include "film/sppm_film.h"
#include "integrator/initial_radius.h"
#include "integrator/photon_methods.h"
#include "integrator/photon_stats.h"
#include "integrator/progressive_integrator.h"
#include "mcmc/adaptive_size.h"
#include "mcmc/chain_mis.h"
#include "mcmc/density_clusters.h"
#include "mcmc/replica_set.h"
#include "sampling/path_depth.h"
#include "scene/camera.h"
#include "scene/embree_bvh.h"
#include "scene/scene.h"

namespace quartet {

struct ReplicaCounters;

struct PhotonSettings {
  int width = 256, height = 256;
  uint64_t seed = 1;
  // 0: all cores. The MCMC methods run one replica set per thread; sppm splits its paths into
  // max(32, 8 × threads) streams that any thread runs, the same streams up to 4 threads.
  int threads = 0;
  // M: light paths traced per iteration, all chains and replica sets together (the seed paper's
  // code's pass); a round of seed Alg. 1 traces tracedPathsPerRound(method) of them.
  uint64_t photonsPerIteration = 100000;
  double alpha = 0.7;  // SPPM radius reduction
  // s0: r_0 = s0 × pixel footprint; 0 = chosen by the uniform probe (initial_radius.h), aiming
  // at photonsPerPoint expected photons per iteration at the median measurement point.
  float radiusScale = 0.f;
  double photonsPerPoint = kDefaultPhotonsPerPoint;
  int maxDepth = kDefaultMaxDepth;
  DirectLight direct = DirectLight::NextEvent;
  // NEE light samples per measurement point per iteration; 0 = automatic: shadow rays about
  // kDirectRayShare of the previous light pass's vertices (PhotonPassCounters::vertices, about its
  // rays; at least 1, at most 64), so that at equal time direct light gets the same effort
  // whichever photon method runs.
  int directSamples = 0;
  // The chains' adaptive mutation (mcmc/adaptive_size.h has the defaults and why).
  float targetAcceptance = kDefaultTargetAcceptance;
  float minMutation = kDefaultMinMutation, maxMutation = kDefaultMaxMutation,
        initialMutation = kDefaultInitialMutation;
  std::optional<MisHeuristic> mis;  // default: the method's
  // Lazy splatting (mcmc/replica_set.h): the same sums as seed Alg. 2's eager splats up to
  // rounding, one splat per update instead of two.
  bool lazySplat = kDefaultLazySplat;
  int burnIn = 0;
  bool independentProposals = false;  // chains as independence samplers (a test switch)
  int exchangeInterval = 1;           // replica exchanges every this many rounds (seed: 1)
  float epsilonS = 1e-4f, epsilonD = 1e-4f;
  int seedCandidates = 100000;                      // method.md §7.1
  ClusterSpace clusterSpace = ClusterSpace::World;  // D_uni clusters (density_clusters.h)
  // Each chain's share of τ for chainRadiance (2 × 96 B per pixel): the viewer keeps it only
  // while its per-chain view is on (setChainImages), quartet-render and the benches never.
  bool chainImages = true;
};

// Returns an empty string when the settings can run, else one line saying what is wrong.
std::string validatePhotonSettings(const PhotonSettings& s);

class PhotonIntegrator : public ProgressiveIntegrator {
 public:
  // Throws std::invalid_argument when `method` is not a photon method (photon_methods.h).
  PhotonIntegrator(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                   std::string_view method, const PhotonSettings& settings);
  ~PhotonIntegrator() override;

  // One iteration; false when control->cancel stopped it (then the integrator must not run
  // again). Without a control the light pass runs in one piece.
  bool runIteration(const IterationControl* control = nullptr);
  bool step(const IterationControl* control) override { return runIteration(control); }
  ProgressiveStats progressiveStats() const override;
  nlohmann::json statsJson() const override { return toJson(stats_); }
  // Proposal-tier edits (architecture.md): target acceptance, mutation bounds, exchange
  // schedule and M take effect from the next iteration, without a reset. Other fields of `s`
  // are ignored (they need a new integrator). Returns a one-line problem, or "" when applied.
  std::string applyProposalSettings(const PhotonSettings& s) override;
  std::vector<float> radiance() const override { return film_.radiance(); }
  std::vector<float> photonRadiance() const override { return film_.photonRadiance(); }
  std::vector<float> radii() const override { return film_.radii(); }
  std::vector<float> sampleCounts() const override;
  // Chain c's contribution to the photon term (seed Eq. 2 share, MIS-weighted), for the
  // viewer's per-chain view; the chains' images sum to radiance() minus the direct term.
  // From the next iteration on; turned on, the chain images hold the iterations since then
  // (SppmFilm::chainRadiance), turned off, their memory is freed.
  bool hasChain(int c) const override { return c >= 0 && c < kChainCount && method_->chains[c]; }
  void setChainImages(bool keep) override { settings_.chainImages = keep; }
  std::vector<float> chainRadiance(int c) const override {
    return film_.chainRadiance(static_cast<size_t>(c));
  }
  const SppmFilm& film() const { return film_; }
  // Frees what only an iteration in flight needs (measurement points, grid, sums, importances,
  // logs), so that writing the images after the last iteration does not add to the peak; the
  // film, the chains' states and the density clusters (their statistics and this iteration's
  // leaf per pixel) stay. A later runIteration allocates the rest again.
  void releaseWorkingMemory() override;
  const PhotonStats& stats() const { return stats_; }
  const PhotonSettings& settings() const { return settings_; }
  const MeasurementPoints& measurementPoints() const { return points_; }

 private:
  struct Impl;
  class Progress;     // the one channel to an IterationControl
  struct PointSums;   // sums over the measurement points
  struct PassTotals;  // the light pass's counters, pooled over the replica units
  void allocateSums();
  size_t pixelCount() const { return static_cast<size_t>(settings_.width) * settings_.height; }
  // runIteration's steps, in order (photon_iteration_steps.cpp). Those that take a Progress
  // return false when cancelled.
  bool traceMeasurementPoints(int directSamples, Progress& progress);
  bool initializeRadii(Progress& progress);
  void buildGrid();
  PointSums computeImportances();
  bool clusterDensities(float* dMax);
  void beginChainIteration();
  bool seedChains(Progress& progress);
  std::vector<int> enabledChains() const;
  void beginLightPass(const std::vector<int>& enabled);
  bool traceLightPass(const std::vector<int>& enabled, Progress& progress);
  PassTotals poolPassCounters();
  std::array<double, kChainCount> combineChains(const ReplicaCounters& pooled,
                                                const std::vector<int>& enabled);
  void updateFilm(const std::array<double, kChainCount>& b);
  void planDirectSamples(uint64_t validPoints, uint64_t lightPassVertices);
  void recordStatistics(const PointSums& points, const PassTotals& pass,
                        const std::array<double, kChainCount>& b, const std::vector<int>& enabled,
                        const PhaseSeconds& phase, int directSamples, double seconds);
  // The previews the steps show.
  IterationProgress directImage(double fraction) const;
  IterationProgress seedingImage(double candidates) const;
  IterationProgress runningEstimate(double fraction, const std::vector<int>& enabled) const;
  const Scene& scene_;
  const EmbreeBvh& bvh_;
  Camera camera_;
  PhotonSettings settings_;
  const PhotonMethod* method_;
  MeasurementPoints points_;
  SppmFilm film_;
  PhotonStats stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quartet

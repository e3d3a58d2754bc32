#pragma once
// The photon integrator's working state, shared by photon_integrator.cpp (construction, the
// split of the light pass over threads, the iteration's spine) and photon_iteration_steps.cpp
// (the steps). Only those two include it.
#include <tbb/task_arena.h>

#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "gather/hash_grid.h"
#include "integrator/photon_accumulators.h"
#include "integrator/photon_evaluator.h"
#include "integrator/photon_integrator.h"
#include "mcmc/chain_mis.h"
#include "mcmc/density_clusters.h"
#include "mcmc/replica_set.h"

namespace quartet {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One replica set with its evaluator (and so its deposit log) and counters: the unit of the light
// pass's deterministic work. Units outnumber the threads and any thread runs any unit, so a
// slower core runs fewer units instead of holding the others at every merge; the logs are
// merged in unit order, so the image depends on the seed and the unit count only.
struct ReplicaUnit {
  PhotonEvaluator evaluator;
  ReplicaSet<PhotonEvaluator> replicas;
  ReplicaCounters counters;
  std::array<double, kChainCount> seedSums{};
  uint64_t seedCandidates = 0;
  ReplicaSet<PhotonEvaluator>::SeedReservoir reservoir;  // of this iteration's seeding
  uint64_t rounds = 0;  // rounds of seed Alg. 1 in this iteration's light pass
  ReplicaUnit(size_t pixels, const ChainConfig& config, uint64_t stream)
      : evaluator(pixels), replicas(config, stream) {
    evaluator.setHalfStream(stream);
  }
};

// The one channel between an iteration and whoever watches or may stop it (IterationControl):
// the steps ask it whether to work in pieces, whether they are cancelled and whether a preview is
// due, at most one per half progress period whichever step shows it.
class PhotonIntegrator::Progress {
 public:
  Progress(const IterationControl* control, Clock::time_point start)
      : control_(control), lastShown_(start) {}
  // A control was given: the probe and the seeding run in pieces of about period().
  bool controlled() const { return control_ != nullptr; }
  bool watched() const { return control_ && control_->onProgress; }
  bool cancellable() const { return control_ && control_->cancel; }
  const std::atomic<bool>* cancelFlag() const { return control_ ? control_->cancel : nullptr; }
  bool cancelled() const { return cancellable() && control_->cancel->load(); }
  double period() const { return control_ ? control_->progressPeriod : 0.5; }
  bool due() const { return watched() && since(lastShown_) >= 0.5 * control_->progressPeriod; }
  void show(const IterationProgress& p) {
    control_->onProgress(p);
    lastShown_ = Clock::now();
  }

 private:
  const IterationControl* control_;
  Clock::time_point lastShown_;
};

struct PhotonIntegrator::PointSums {
  double radius = 0.0, s = 0.0, sd = 0.0;  // Σ r_j, Σ σ_S, Σ σ_S σ_D
  uint64_t valid = 0;
  float areaMax = 0.f;
  void join(const PointSums& o) {
    radius += o.radius, s += o.s, sd += o.sd, valid += o.valid;
    areaMax = glm::max(areaMax, o.areaMax);
  }
};

struct PhotonIntegrator::PassTotals {
  ReplicaCounters chains;
  PhotonPassCounters paths;
};

struct PhotonIntegrator::Impl {
  mutable tbb::task_arena arena;  // execute() is not const; the running estimate uses it
  HashGrid grid;
  std::vector<std::unique_ptr<ReplicaUnit>> units;
  DensityClusters clusters;
  std::vector<vec3> clusterKeys;  // Image: pixel centres (World reads the points' positions)
  // Sized without initialisation and written in parallel (math/overwrite_allocator.h).
  OverwriteVector<uint8_t> validPoint;
  OverwriteVector<float> importanceS, importanceSD;
  PhotonAccumulators acc;  // this iteration's sums, all units
  // This iteration's inputs, which the evaluators and replica sets hold by pointer until its
  // light pass ends (beginChainIteration, beginLightPass).
  PhotonPassContext ctx;
  ChainMisContext mis, densityMis;
  std::vector<std::vector<dvec3>> phiChain;  // b_c/N_c Φ_c per chain, while chain images are on
  std::array<double, kChainCount> previousNorm{};  // b^(p); 0 where unknown
  double previousMeanS = 0.0, previousMeanSD = 0.0;
  uint64_t iteration = 0;
  uint64_t lastRounds = 0;
  double lastPathsPerSecond = 0.0;  // of the last light pass run in pieces
  int autoDirectSamples = 1;
  uint64_t chunkPaths;  // the light pass's next chunk (deterministic)

  explicit Impl(int threads);
  std::vector<DepositLog*> logs() const {
    std::vector<DepositLog*> out;
    for (const auto& k : units) out.push_back(&k->evaluator.log());
    return out;
  }
  size_t logEntries() const {
    size_t n = 0;
    for (const auto& k : units) n += k->evaluator.log().entries();
    return n;
  }
  void mergeLogs() {
    const std::vector<DepositLog*> all = logs();
    mergeDepositLogs(arena, all, &acc);
  }

  // Step 5's rounds (after beginPass): every unit's replica set advances to its share of
  // cumulative path budgets, photonsPerIteration (M) paths in all. Chunks (kLogEntriesPerThread)
  // end in a merge of the logs, after which a due preview shows estimate(fraction of the pass);
  // when someone watches or may cancel, a chunk is cut further into pieces of about the progress
  // period at the last piece's rate (a piece's end only polls the cancel flag: merging there would
  // make the order of the sums depend on timing). Between pieces the threads are idle. False when
  // cancelled.
  bool runLightPass(uint64_t photonsPerIteration, Progress& progress,
                    const std::function<IterationProgress(double)>& estimate);
};

}  // namespace quartet

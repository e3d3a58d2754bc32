#include "integrator/photon_integrator.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gather/hash_grid.h"
#include "integrator/for_each_pixel.h"
#include "integrator/for_each_stream.h"
#include "integrator/photon_accumulators.h"
#include "integrator/photon_evaluator.h"
#include "mcmc/density_clusters.h"
#include "mcmc/replica_set.h"
#include "metrics/cost_profile.h"

namespace quartet {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr uint64_t kReplicaStream = 0x5245504c;  // "REPL"
// Shadow rays per light-pass vertex (PhotonPassCounters::vertices) for automatic direct samples:
// the camera pass was ~1% of an iteration with one sample per point; a tenth buys direct light a
// few samples per point per iteration at 128² without taking much from the photons.
constexpr double kDirectRayShare = 0.1;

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

// seed Alg. 4's normalizations from pooled accumulators, b_{e_i} = b_{e_{i−1}} · accum/samples
// (a chain without valid samples is left out, method.md §3.3), and seed Eq. 2's per-chain
// scale b_c/N_c.
struct ChainScales {
  std::array<double, kChainCount> b{1.0, 0.0, 0.0, 0.0};
  std::array<double, kChainCount> scale{};
};

ChainScales chainScales(const ReplicaCounters& pooled, const std::vector<int>& enabled) {
  ChainScales s;
  for (size_t i = 1; i < enabled.size(); ++i) {
    const ChainCounters& n = pooled.chain[enabled[i]];
    const double prev = s.b[enabled[i - 1]];
    s.b[enabled[i]] =
        n.normSamples > 0 && prev > 0.0 ? prev * n.normAccum / double(n.normSamples) : 0.0;
  }
  for (int c : enabled) {
    const double n = static_cast<double>(pooled.chain[c].samples);
    s.scale[c] = n > 0.0 && s.b[c] > 0.0 && std::isfinite(s.b[c]) ? s.b[c] / n : 0.0;
  }
  return s;
}

// Replica units per render. Uniform SPPM's L0 carries no state from one path to the next, so its
// paths are split into max(32, 8 × threads) streams that the threads take as they come free: a
// chunk's end then waits on average half a stream (1/32 of a thread's share at two threads)
// where one stream per thread waited for whichever thread the host slowed (docs/performance.md,
// session 10: ~2 % of the light pass in calm hours). Up to 4 threads the streams, and so the
// paths, do not depend on the thread count.
// The MCMC methods keep one replica set per thread, each as long as it can be: a chain enters
// every iteration out of equilibrium for the new targets (re-evaluated or stale states, §7.2),
// and the shorter its share of the iteration the larger the bias no number of iterations
// removes. On the IOR-1 furnace (8², 1000 iterations, 3 seeds) fourchain's relMSE levelled off
// at ~0.001 with 8 sets of 600 paths per iteration, where one set of 4800 reached 0.0002–0.0003
// (l0l3 the same; sppm and rapt were not affected).
int replicaUnitCount(const PhotonMethod& method, int threads) {
  for (int c = 1; c < kChainCount; ++c)
    if (method.chains[c]) return threads;
  return uniformStreamCount(threads);
}

// The light pass merges its deposit logs (photon_accumulators.h) at chunk boundaries that depend
// only on what the chunks before traced, so the sums are added in the same order on every run.
// A chunk ends when the logs would hold about kLogEntriesPerThread entries per thread (4–20 B
// each: a few MB per thread whatever the image size) or the paths would have traced
// kChunkRaysPerThread rays per thread (≈ 0.1 s: the viewer's running estimate is refreshed at
// merges), whichever comes first.
constexpr double kLogEntriesPerThread = 1 << 18;
constexpr double kChunkRaysPerThread = 1 << 19;
// Per thread:
constexpr uint64_t kMinChunkPaths = 128, kMaxChunkPaths = 1 << 13;
// The first chunk, in all:
constexpr uint64_t kFirstChunkPaths = 4096;
// A log's bin that held more than 4× its share of a full chunk is freed after the merge (64 bins
// per log; the units share a chunk's entries).
constexpr double kMaxRetainedEntriesPerBinPerThread = 4.0 * kLogEntriesPerThread / 64;
// Seeding previews its candidates' photons through the same logs, merged after each piece.
constexpr int kMaxPreviewSeedsPerThread = 2048;

}  // namespace

std::string validatePhotonSettings(const PhotonSettings& s) {
  if (!findPhotonMethod(s.method)) return "unknown method '" + s.method + "'";
  if (s.width < 1 || s.height < 1) return "image size must be positive";
  if (s.photonsPerIteration < 1) return "photons per iteration (M) must be at least 1";
  if (!(s.alpha > 0.0 && s.alpha < 1.0)) return "alpha must be in (0, 1)";
  if (!(s.radiusScale >= 0.f) || !std::isfinite(s.radiusScale))
    return "radius scale must be a positive number (or 0: chosen automatically)";
  if (!(s.photonsPerPoint > 0.0) || !std::isfinite(s.photonsPerPoint))
    return "photons per point must be a positive number";
  if (s.maxDepth < 1 || s.maxDepth > kMaxDepthLimit)
    return "max depth must be in 1.." + std::to_string(kMaxDepthLimit) + " for photon methods";
  if (!(s.targetAcceptance > 0.f && s.targetAcceptance < 1.f))
    return "target acceptance must be in (0, 1)";
  if (!(s.minMutation > 0.f && s.minMutation <= s.maxMutation && s.maxMutation <= 1.f))
    return "mutation bounds must satisfy 0 < min <= max <= 1";
  if (!(s.initialMutation >= s.minMutation && s.initialMutation <= s.maxMutation))
    return "initial mutation size must lie within the mutation bounds";
  if (s.burnIn < 0) return "burn-in must be >= 0";
  if (!(s.epsilonS > 0.f) || !(s.epsilonD > 0.f)) return "epsilon floors must be positive";
  if (s.seedCandidates < 1) return "seed candidates must be at least 1";
  if (s.exchangeInterval < 1) return "exchange interval must be at least 1";
  if (s.threads < 0) return "threads must be >= 0";
  if (s.directSamples < 0 || s.directSamples > 4096)
    return "direct samples must be in [0, 4096] (0: automatic)";
  return {};
}

struct PhotonIntegrator::Impl {
  mutable tbb::task_arena arena;  // execute() is not const; the running estimate uses it
  HashGrid grid;
  std::vector<std::unique_ptr<ReplicaUnit>> units;
  DensityClusters clusters;
  std::vector<vec3> clusterKeys;  // Image: pixel centres (World reads the points' positions)
  // Sized without initialisation and written in parallel (math/overwrite_allocator.h).
  OverwriteVector<uint8_t> validPoint;
  OverwriteVector<float> importanceS, importanceSD;
  PhotonAccumulators acc;                    // this iteration's sums, all units
  std::vector<std::vector<dvec3>> phiChain;  // b_c/N_c Φ_c per chain, while chain images are on
  std::array<double, kChainCount> previousNorm{};  // b^(p); 0 where unknown
  double previousMeanS = 0.0, previousMeanSD = 0.0;
  uint64_t iteration = 0;
  uint64_t lastRounds = 0;
  double lastPathsPerSecond = 0.0;  // of the last light pass run in pieces
  int autoDirectSamples = 1;
  uint64_t chunkPaths = kFirstChunkPaths;  // the light pass's next chunk (deterministic)

  explicit Impl(int threads) : arena(threads > 0 ? threads : tbb::task_arena::automatic) {}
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
  // cumulative path budgets. Chunks (kLogEntriesPerThread) end in a merge of the logs and a call
  // of merged(fraction of the pass) when someone watches; when someone watches or may cancel,
  // a chunk is cut further into pieces of about the progress period at the last piece's rate
  // (a piece's end only polls the cancel flag: merging there would make the order of the sums
  // depend on timing). Between pieces the threads are idle. False when cancelled.
  bool runLightPass(uint64_t total, const IterationControl* control,
                    const std::function<void(double)>& merged) {
    const int unitCount = static_cast<int>(units.size());
    auto unitBudget = [&](int u, uint64_t paths) {
      return paths / unitCount + (static_cast<uint64_t>(u) < paths % unitCount ? 1 : 0);
    };
    const std::atomic<bool>* cancel = control ? control->cancel : nullptr;
    const bool inPieces = control && (control->onProgress || cancel);
    const double period = control && control->progressPeriod > 0.0 ? control->progressPeriod : 0.5;
    auto tracedSoFar = [&](uint64_t* paths, uint64_t* rays) {
      *paths = *rays = 0;
      for (const auto& k : units)
        *paths += k->evaluator.counters().paths, *rays += k->evaluator.counters().vertices;
    };
    uint64_t chunkPathsBefore = 0, chunkRaysBefore = 0;
    tracedSoFar(&chunkPathsBefore, &chunkRaysBefore);
    const int threads = arena.max_concurrency();
    const auto maxRetainedPerBin =
        static_cast<size_t>(kMaxRetainedEntriesPerBinPerThread * threads / unitCount);
    uint64_t done = 0, chunkEnd = std::min(total, chunkPaths);
    double pathsPerSecond = lastPathsPerSecond;
    while (true) {
      uint64_t target = chunkEnd;
      if (inPieces) {
        const double piece = pathsPerSecond > 0.0 ? pathsPerSecond * period : 512.0;
        target = std::min<uint64_t>(target, done + std::max<uint64_t>(256, uint64_t(piece)));
      }
      const auto pieceStart = Clock::now();
      forEachStream(arena, unitCount, [&](int u) {
        ReplicaUnit& k = *units[u];
        k.replicas.advance(k.evaluator, unitBudget(u, target), cancel);
      });
      if (cancel && cancel->load()) return false;
      const double pieceSeconds = since(pieceStart);
      if (pieceSeconds > 0.0) pathsPerSecond = double(target - done) / pieceSeconds;
      done = target;
      if (done == chunkEnd) {
        // The next chunk's size from this one's entries and rays per traced path: counts that
        // depend on the seed alone, so the chunk boundaries (and the sums' order) do too.
        uint64_t paths = 0, rays = 0;
        tracedSoFar(&paths, &rays);
        const double traced = double(std::max<uint64_t>(1, paths - chunkPathsBefore));
        const double entriesPerPath = std::max(1.0, double(logEntries()) / traced);
        const double raysPerPath = std::max(1.0, double(rays - chunkRaysBefore) / traced);
        const double next =
            std::min(kLogEntriesPerThread / entriesPerPath, kChunkRaysPerThread / raysPerPath) *
            threads;
        chunkPaths = std::clamp(static_cast<uint64_t>(next), kMinChunkPaths * threads,
                                kMaxChunkPaths * threads);
        chunkPathsBefore = paths;
        chunkRaysBefore = rays;
        mergeLogs();
        for (const auto& k : units) k->evaluator.log().trim(maxRetainedPerBin);
        if (done >= total) break;
        chunkEnd = std::min(total, done + chunkPaths);
        if (control && control->onProgress) merged(double(done) / double(total));
      }
    }
    if (inPieces && pathsPerSecond > 0.0) lastPathsPerSecond = pathsPerSecond;
    return true;
  }
};

PhotonIntegrator::PhotonIntegrator(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                                   const PhotonSettings& settings)
    : scene_(scene),
      bvh_(bvh),
      camera_(camera),
      settings_(settings),
      method_(findPhotonMethod(settings.method)),
      film_(settings.width, settings.height),
      impl_(std::make_unique<Impl>(settings.threads)) {
  if (!method_) throw std::invalid_argument("unknown photon method '" + settings.method + "'");
  const size_t pixels = static_cast<size_t>(settings.width) * settings.height;
  ChainConfig config;
  config.enabled = method_->chains;
  config.targetAcceptance = settings.targetAcceptance;
  config.minSize = settings.minMutation;
  config.maxSize = settings.maxMutation;
  config.initialSize = settings.initialMutation;
  config.lazySplat = settings.lazySplat;
  config.burnIn = settings.burnIn;
  config.independentProposals = settings.independentProposals;
  config.exchangeInterval = settings.exchangeInterval;
  const int units = replicaUnitCount(*method_, impl_->arena.max_concurrency());
  for (int u = 0; u < units; ++u)
    impl_->units.push_back(std::make_unique<ReplicaUnit>(
        pixels, config, hashIndices(settings.seed, kReplicaStream, static_cast<uint64_t>(u))));
  allocateSums();
  stats_.method = settings.method;
  for (int c = 0; c < kChainCount; ++c) stats_.chains[c].enabled = method_->chains[c];
}

PhotonIntegrator::~PhotonIntegrator() = default;

void PhotonIntegrator::allocateSums() {
  std::array<bool, kChainCount> flux{};
  for (int c = 0; c < kChainCount; ++c) flux[c] = c == 0 || method_->chains[c];
  impl_->acc.allocate(static_cast<size_t>(settings_.width) * settings_.height, flux);
}

std::string PhotonIntegrator::applyProposalSettings(const PhotonSettings& s) {
  PhotonSettings next = settings_;
  next.targetAcceptance = s.targetAcceptance;
  next.minMutation = s.minMutation;
  next.maxMutation = s.maxMutation;
  next.exchangeInterval = s.exchangeInterval;
  next.photonsPerIteration = s.photonsPerIteration;
  next.initialMutation = std::clamp(next.initialMutation, next.minMutation, next.maxMutation);
  if (std::string problem = validatePhotonSettings(next); !problem.empty()) return problem;
  settings_ = next;
  for (auto& w : impl_->units) {
    w->replicas.setProposalSettings(next.targetAcceptance, next.minMutation, next.maxMutation);
    w->replicas.setExchangeInterval(next.exchangeInterval);
  }
  return {};
}

void PhotonIntegrator::releaseWorkingMemory() {
  Impl& m = *impl_;
  points_ = MeasurementPoints{};
  m.grid = HashGrid{};
  m.acc = PhotonAccumulators{};
  releaseStorage(m.importanceS);
  releaseStorage(m.importanceSD);
  releaseStorage(m.validPoint);
  m.phiChain = {};
  for (auto& k : m.units) k->evaluator.log().release();
}

bool PhotonIntegrator::runIteration(const IterationControl* control) {
  Impl& m = *impl_;
  const auto start = Clock::now();
  const size_t pixels = static_cast<size_t>(settings_.width) * settings_.height;
  const int unitCount = static_cast<int>(m.units.size());
  PhaseSeconds phase;
  if (m.acc.photons.size() != pixels) allocateSums();

  // 1. Camera pass (method.md §2.1).
  markPhase(CostComponent::CameraPass);
  CameraPassSettings cs;
  cs.width = settings_.width;
  cs.height = settings_.height;
  cs.seed = settings_.seed;
  cs.maxDepth = settings_.maxDepth;
  cs.directLight = settings_.direct;
  cs.directSamples = settings_.directSamples > 0 ? settings_.directSamples : m.autoDirectSamples;
  cs.footprints = !film_.radiiInitialized();
  // Before the first iteration lands the viewer has nothing to show but this: the camera pass's
  // direct and emitted light, a useful image of the scene within the camera pass's time, shown
  // as the pass goes (the pixels not yet traced black) when it takes longer than a refresh.
  const bool watchedFirst = control && control->onProgress && film_.iterations() == 0;
  Clock::time_point lastProgress = start;
  IterationProgress directImage;
  auto showDirect = [&](double fraction) {
    directImage.directOnly = true;
    directImage.fraction = fraction;
    directImage.radiance.resize(3 * pixels);
    for (size_t j = 0; j < pixels; ++j)
      for (int c = 0; c < 3; ++c) directImage.radiance[3 * j + c] = points_.direct[j][c];
    control->onProgress(directImage);
    lastProgress = Clock::now();
  };
  CameraPassBetween between;
  if (control && (watchedFirst || control->cancel))
    between = [&](double fraction) {
      if (control->cancel && control->cancel->load()) return false;
      if (watchedFirst && since(lastProgress) >= 0.5 * control->progressPeriod)
        showDirect(fraction);
      return true;
    };
  if (!traceCameraPass(scene_, bvh_, camera_, cs, m.iteration, m.arena, &points_, between))
    return false;  // cancelled: the caller drops this integrator's state
  if (watchedFirst) showDirect(1.0);
  if (!film_.radiiInitialized()) {
    const float s0 = settings_.radiusScale;
    if (s0 > 0.f) {
      stats_.radiusScale = s0;
      film_.initializeRadii(points_.footprintRadii(), s0);
    } else {
      // Watched or cancellable: the probe in pieces too (it costs up to one uniform light
      // pass), showing its own photons' image as it goes.
      ProbePieces pieces;
      pieces.period = control ? control->progressPeriod : 0.5;
      pieces.wantImage = control && control->onProgress;
      pieces.between = [&](double fraction, const std::vector<float>* image) {
        if (control->cancel && control->cancel->load()) return false;
        if (control->onProgress && since(lastProgress) >= 0.5 * pieces.period) {
          IterationProgress progress;
          progress.fraction = fraction;
          progress.probing = true;
          progress.radiance = image ? *image : directImage.radiance;
          control->onProgress(progress);
          lastProgress = Clock::now();
        }
        return true;
      };
      markPhase(CostComponent::RadiusProbe);
      ProbeBuffers buffers;
      buffers.grid = &m.grid;
      buffers.accumulators = &m.acc;
      // The probe's buffers are per thread: the first units' evaluators lend theirs.
      for (int w = 0; w < m.arena.max_concurrency(); ++w)
        buffers.evaluators.push_back(&m.units[static_cast<size_t>(w)]->evaluator);
      const InitialRadiusProbe probe = probeInitialRadius(
          scene_, bvh_, &points_, settings_.photonsPerIteration, minPhotonDepth(settings_.direct),
          settings_.maxDepth, settings_.photonsPerPoint, settings_.seed, m.arena,
          control ? &pieces : nullptr, &buffers);
      if (probe.cancelled) return false;
      stats_.radiusScale = probe.scale;
      stats_.radiusScaleAutomatic = true;
      stats_.probeMedianPhotons = probe.medianPhotons;
      film_.initializeRadii(probe.radius, 1.f);
    }
    points_.releaseFootprints();
  }
  phase.cameraPass = since(start);

  // 2. Range search over the points with their current radii.
  markPhase(CostComponent::GridBuild);
  auto t = Clock::now();
  // r_j lives in the points' keys (float: the film keeps the double), which every loop below
  // reads for it.
  forEachPixel(m.arena, pixels, [&](size_t j) {
    points_.keys[j].setRadius(static_cast<float>(film_.pixels()[j].radius),
                              points_.points[j].curvature);
  });
  m.grid.build(points_, m.arena);
  phase.gridBuild = since(t);
  markPhase(CostComponent::Importances);
  t = Clock::now();

  // 3. Per-point importances (method.md §2.3, §3.1): I_2 = σ_S, I_3 = σ_S σ_D, each / its mean.
  // A_j = π r_j² (0 at invalid points) waits in importanceS until σ_S replaces it, D_uni in
  // importanceSD until σ_S σ_D does: no per-pixel scratch of their own (issue 11's memory).
  m.importanceS.resize(pixels);
  m.importanceSD.resize(pixels);
  forEachPixel(m.arena, pixels, [&](size_t j) { m.importanceS[j] = m.importanceSD[j] = 0.f; });
  OverwriteVector<float>& area = m.importanceS;
  // Sums by a deterministic reduction (the same association whatever the thread count), so
  // the means, and the chains' targets, do not depend on scheduling.
  struct PointSums {
    double radius = 0.0, s = 0.0, sd = 0.0;
    uint64_t valid = 0;
    float areaMax = 0.f;
    void join(const PointSums& o) {
      radius += o.radius, s += o.s, sd += o.sd, valid += o.valid;
      areaMax = glm::max(areaMax, o.areaMax);
    }
  };
  auto reducePixels = [&](auto&& body) {
    return m.arena.execute([&] {
      return tbb::parallel_deterministic_reduce(
          tbb::blocked_range<size_t>(0, pixels, 4096), PointSums{},
          [&](const tbb::blocked_range<size_t>& r, PointSums sums) {
            for (size_t j = r.begin(); j != r.end(); ++j) body(j, sums);
            return sums;
          },
          [](PointSums a, const PointSums& b) {
            a.join(b);
            return a;
          });
    });
  };
  const PointSums pointSums = reducePixels([&](size_t j, PointSums& sums) {
    const HitKey& key = points_.keys[j];
    if (!key.valid) return;
    area[j] = kPi * key.radius * key.radius;
    sums.areaMax = glm::max(sums.areaMax, area[j]);
    sums.radius += key.radius;
    ++sums.valid;
  });
  const float areaMax = pointSums.areaMax;
  const uint64_t valid = pointSums.valid;
  const double radiusSum = pointSums.radius;
  float dMax = 0.f;
  if (method_->chains[3]) {
    m.validPoint.resize(pixels);
    forEachPixel(m.arena, pixels, [&](size_t j) { m.validPoint[j] = area[j] > 0.f; });
    if (settings_.clusterSpace == ClusterSpace::Image && m.clusterKeys.empty())
      m.clusterKeys = DensityClusters::imageKeys(settings_.width, settings_.height);
    const KeyView keys = settings_.clusterSpace == ClusterSpace::World
                             ? KeyView(&points_.keys[0].p, sizeof(HitKey), pixels)
                             : KeyView(m.clusterKeys);
    // The hierarchy is built once, over the first iteration's points (the paper builds it up
    // front); later points find their leaf by position.
    if (!m.clusters.built()) m.arena.execute([&] { m.clusters.build(keys, m.validPoint); });
    m.arena.execute([&] { m.clusters.assign(keys, m.validPoint); });
    if (m.acc.splats.size() != m.clusters.nodeCount())
      m.acc.allocateDensity(m.clusters.nodeCount());
    m.acc.leafOf = m.clusters.leaves();
    for (auto& k : m.units) k->evaluator.log().setNodes(m.clusters.nodeCount());
  }
  OverwriteVector<float>& density = m.importanceSD;
  const bool haveDensity = method_->chains[3] &&
                           m.arena.execute([&] { return m.clusters.densities(density, &dMax); }) &&
                           dMax > 0.f;
  const PointSums sigmaSums = reducePixels([&](size_t j, PointSums& sums) {
    if (!(area[j] > 0.f)) return;
    const float sigmaS = 1.f / (area[j] / areaMax + settings_.epsilonS);
    const float sigmaD = haveDensity ? 1.f / (density[j] / dMax + settings_.epsilonD)
                                     : 1.f;  // iteration 1: I_3 = σ_S
    m.importanceS[j] = sigmaS;
    m.importanceSD[j] = sigmaS * sigmaD;
    sums.s += sigmaS;
    sums.sd += double(sigmaS) * sigmaD;
  });
  const double meanS = valid ? sigmaSums.s / valid : 1.0;
  const double meanSD = valid ? sigmaSums.sd / valid : 1.0;
  forEachPixel(m.arena, pixels, [&](size_t j) {
    m.importanceS[j] = static_cast<float>(m.importanceS[j] / meanS);
    m.importanceSD[j] = static_cast<float>(m.importanceSD[j] / meanSD);
  });
  // Last iteration's b^(p) referred to last iteration's means; bring them to this one's scale.
  if (m.previousMeanS > 0.0) m.previousNorm[2] *= m.previousMeanS / meanS;
  if (m.previousMeanSD > 0.0) m.previousNorm[3] *= m.previousMeanSD / meanSD;
  m.previousMeanS = meanS;
  m.previousMeanSD = meanSD;

  PhotonPassContext ctx;
  ctx.scene = &scene_;
  ctx.bvh = &bvh_;
  ctx.points = &points_;
  ctx.grid = &m.grid;
  ctx.importanceS = m.importanceS;
  ctx.importanceSD = m.importanceSD;
  ctx.maxDepth = settings_.maxDepth;
  ctx.minDepth = minPhotonDepth(settings_.direct);
  if (m.acc.density()) ctx.densityLeaf = m.acc.leafOf;

  // 4. Re-evaluate stored states against the new points (§7.2); seed chains that have never
  // had a visible state (§7.1), estimating b from the same candidates.
  bool needSeed = false;
  for (int c = 1; c < kChainCount; ++c)
    needSeed |= method_->chains[c] && !(m.previousNorm[c] > 0.0);
  // Only the MCMC methods seed: one unit per thread (replicaUnitCount).
  const int candidatesPerUnit = (settings_.seedCandidates + unitCount - 1) / unitCount;
  markPhase(CostComponent::Seeding);
  m.acc.clear(m.arena);
  forEachStream(m.arena, unitCount, [&](int u) {
    ReplicaUnit& k = *m.units[u];
    k.evaluator.beginIteration(&ctx, m.iteration);
    k.evaluator.setCountingPhotons(false);
    k.counters = {};
    k.seedSums = {};
    k.seedCandidates = 0;
    k.reservoir = {};
    if (m.iteration > 0) k.replicas.reevaluate(k.evaluator);
  });
  // Seeding costs about a uniform light pass: in pieces too when watched, the candidates'
  // uniform photons shown as a one-iteration image (then cleared from chain 0's sums).
  const bool previewSeeds = needSeed && control && control->onProgress;
  double seedsPerSecond = 0.0;
  for (int done = 0; needSeed && done < candidatesPerUnit;) {
    int target = candidatesPerUnit;
    if (control) {
      // Half a period, as the probe's pieces (initial_radius.cpp).
      const double piece =
          seedsPerSecond > 0.0 ? seedsPerSecond * 0.5 * control->progressPeriod / unitCount : 64.0;
      target = std::min(candidatesPerUnit, done + std::max(64, int(piece)));
    }
    if (previewSeeds) target = std::min(target, done + kMaxPreviewSeedsPerThread);
    const auto pieceStart = Clock::now();
    forEachStream(m.arena, unitCount, [&](int u) {
      ReplicaUnit& k = *m.units[u];
      k.replicas.seed(k.evaluator, target - done, &k.seedSums, &k.reservoir, previewSeeds);
      k.seedCandidates = target;
    });
    const double seconds = since(pieceStart);
    if (seconds > 0.0) seedsPerSecond = double(target - done) * unitCount / seconds;
    done = target;
    if (previewSeeds) m.mergeLogs();  // the preview's order does not matter: it is cleared
    if (control && control->cancel && control->cancel->load()) return false;
    if (previewSeeds && done < candidatesPerUnit &&
        since(lastProgress) >= 0.5 * control->progressPeriod) {
      // L_j = direct_j + Σ contributions / (π r_j² · candidates so far): one SPPM iteration.
      IterationProgress progress;
      progress.fraction = 0.0;
      progress.seeding = true;
      progress.radiance.assign(3 * pixels, 0.f);
      const double n = double(done) * unitCount;
      for (size_t j = 0; j < pixels; ++j) {
        const dvec3 phi(m.acc.phi[0][j]);
        const double r = points_.keys[j].radius, area = kPi * r * r;
        const dvec3 l = dvec3(points_.direct[j]) + (area > 0.0 ? phi / (area * n) : dvec3(0.0));
        for (int c = 0; c < 3; ++c) progress.radiance[3 * j + c] = static_cast<float>(l[c]);
      }
      control->onProgress(progress);
      lastProgress = Clock::now();
    }
  }
  if (previewSeeds) m.acc.clear(m.arena);
  if (needSeed) {
    std::array<double, kChainCount> sums{};
    uint64_t candidates = 0;
    for (const auto& k : m.units) {
      for (int c = 0; c < kChainCount; ++c) sums[c] += k->seedSums[c];
      candidates += k->seedCandidates;
    }
    for (int c = 1; c < kChainCount; ++c)
      if (!(m.previousNorm[c] > 0.0) && sums[c] > 0.0)
        m.previousNorm[c] = sums[c] / double(candidates);
  }
  m.previousNorm[0] = 1.0;

  // 5. Light pass: M traced light paths, all chains together, as the seed paper's code counts
  // its pass (../shared/peer: "10^5 traced light paths per pass (all chains together)"), so
  // an iteration costs about the same whichever method runs and every method shrinks its radii
  // and averages its direct light over the same number of iterations per traced path. A round of
  // seed Alg. 1 traces tracedPathsPerRound paths; the rounds are split over the units'
  // independent replica sets.
  std::vector<int> enabled;
  for (int c = 0; c < kChainCount; ++c)
    if (c == 0 || method_->chains[c]) enabled.push_back(c);
  const int last = static_cast<int>(enabled.size()) - 1;
  const double M = static_cast<double>(settings_.photonsPerIteration);
  // N_c for the MIS weights is planned before the pass: last iteration's rounds (RAPT's
  // schedule makes a round's cost depend on the visible fraction), else the nominal count. Any
  // positive N_c keep the weights a partition of unity (seed, after Alg. 5).
  const double R = m.lastRounds > 0
                       ? double(m.lastRounds)
                       : double(roundsPerIteration(*method_, settings_.photonsPerIteration));
  ChainMisContext mis;
  mis.heuristic = settings_.mis.value_or(method_->mis);
  for (int i = 0; i <= last; ++i) {
    const int c = enabled[i];
    const bool middle = i > 0 && i < last && last >= 2;
    if (method_->splats[c]) mis.samples[c] = middle ? R / (last - 1) : R;
    mis.previousNorm[c] = m.previousNorm[c];
  }
  // Ψ's own MIS over the chains that feed D_uni (method.md §3.1: L0–L2, L3's weight 0).
  ChainMisContext densityMis = mis;
  for (int c = PhotonEvaluator::kDensityChains; c < kChainCount; ++c) densityMis.samples[c] = 0.0;
  for (auto& k : m.units) {
    k->evaluator.setCountingPhotons(true);
    k->replicas.beginPass(mis, densityMis, &k->counters);
  }
  phase.chainSetup = since(t);
  t = Clock::now();
  markPhase(CostComponent::LightPass);
  const bool finished =
      m.runLightPass(settings_.photonsPerIteration, control, [&](double fraction) {
        if (since(lastProgress) < 0.5 * control->progressPeriod) return;
        control->onProgress(runningEstimate(fraction, enabled));
        lastProgress = Clock::now();
      });
  if (!finished) return false;  // cancelled: the caller drops this integrator's state
  for (auto& k : m.units) {
    k->replicas.finishPass(k->evaluator);
    k->rounds = k->replicas.passRounds();
  }
  m.mergeLogs();  // the lazy splats finishPass flushed
  phase.lightPass = since(t);
  markPhase(CostComponent::FilmUpdate);
  t = Clock::now();

  // 6. Normalizations from the pooled accumulators (seed Alg. 4, chainScales).
  ReplicaCounters pooled;
  PhotonPassCounters passCounters;
  m.lastRounds = 0;
  for (const auto& k : m.units) {
    m.lastRounds += k->rounds;
    pooled.merge(k->counters);
    passCounters.merge(k->evaluator.counters());
  }
  const ChainScales scales = chainScales(pooled, enabled);
  const std::array<double, kChainCount>& b = scales.b;
  const std::array<double, kChainCount>& scale = scales.scale;
  const bool chainImages = settings_.chainImages;
  if (chainImages) {
    m.phiChain.resize(kChainCount);
    for (auto& p : m.phiChain) p.assign(pixels, dvec3(0.0));
  } else {
    m.phiChain = {};
    film_.dropChainImages();
  }
  // Φ̂ = Σ_c b_c/N_c Φ_c into chain 0's buffer, Ψ = Σ_c b_c/N_c Ψ_c into chain 0's halves, in
  // place: one iteration's sums need no second set of buffers.
  PhotonAccumulators& acc = m.acc;
  forEachPixel(m.arena, pixels, [&](size_t j) {
    dvec3 phi(0.0);
    for (int c : enabled) {
      const dvec3 share = scale[c] * dvec3(acc.phi[c][j]);
      if (chainImages) m.phiChain[c][j] = share;
      phi += share;
    }
    acc.phi[0][j] = vec3(phi);
  });
  if (acc.density())
    forEachPixel(m.arena, acc.splats.size(), [&](size_t n) {
      for (int h = 0; h < 2; ++h) {
        double psi = 0.0;
        for (int c = 0; c < kDensityChains; ++c) psi += scale[c] * acc.psi[c][h][n];
        acc.psi[0][h][n] = static_cast<float>(psi);
      }
    });

  // 7. SPPM update (method.md §2.7) with N_ref = M; 8. the D_uni estimate for the next iteration.
  const auto perChain = chainImages ? std::span<const std::vector<dvec3>>(m.phiChain)
                                    : std::span<const std::vector<dvec3>>();
  film_.beginUpdate(perChain.size());
  forEachPixelRange(m.arena, pixels, [&](size_t begin, size_t end) {
    film_.updatePixels(begin, end, acc.phi[0], acc.photons, M, settings_.alpha, points_.direct,
                       perChain);
  });
  film_.finishUpdate(M);
  if (method_->chains[3]) {
    // I_2 is not read after the light pass: its storage takes A_j again.
    forEachPixel(m.arena, pixels, [&](size_t j) {
      const HitKey& key = points_.keys[j];
      m.importanceS[j] = key.valid ? kPi * key.radius * key.radius : 0.f;
    });
    m.clusters.accumulateLeafSums(acc.psi[0][0], acc.psi[0][1], acc.splats, m.importanceS);
  }
  for (int c = 1; c < kChainCount; ++c)
    if (b[c] > 0.0 && std::isfinite(b[c])) m.previousNorm[c] = b[c];
  phase.filmUpdate = since(t);

  // Direct-light effort for the next iteration, tied to this light pass's effort.
  if (valid > 0) {
    const double share = kDirectRayShare * double(passCounters.vertices) / double(valid);
    m.autoDirectSamples = static_cast<int>(std::clamp(std::lround(share), 1l, 64l));
  }
  stats_.directSamples = cs.directSamples;

  // Statistics.
  markPhase(CostComponent::Other);
  ++m.iteration;
  stats_.iterations = m.iteration;
  stats_.elapsedSeconds += since(start);
  stats_.lightPaths += passCounters.paths;
  stats_.deposits += passCounters.deposits;
  stats_.lightPassRays += passCounters.rays;
  stats_.lastIterationLightPassRays = passCounters.rays;
  stats_.lastIterationDeposits = passCounters.deposits;
  stats_.cameraRays += points_.counters.rays;
  stats_.cameraShadowRays += points_.counters.shadowRays;
  stats_.uniformPaths += passCounters.uniformPaths;
  stats_.uniformVisible += passCounters.uniformVisible;
  stats_.visibleFraction =
      stats_.uniformPaths ? double(stats_.uniformVisible) / stats_.uniformPaths : 0.0;
  stats_.visiblePathFound = stats_.visiblePathFound || passCounters.visiblePaths > 0;
  stats_.validPoints = valid;
  stats_.meanRadius = valid ? radiusSum / valid : 0.0;
  stats_.droppedNonFinite += passCounters.droppedNonFinite + points_.counters.droppedNonFinite;
  for (int c = 0; c < kChainCount; ++c) {
    ChainReport& r = stats_.chains[c];
    if (!r.enabled) continue;
    const ChainCounters& k = pooled.chain[c];
    r.samplesIteration = k.samples;
    r.samplesTotal += k.samples;
    r.proposalsIteration = k.proposals;
    r.acceptsIteration = k.accepts;
    r.proposalsTotal += k.proposals;
    r.acceptsTotal += k.accepts;
    r.staleSteps += k.staleSteps;
    r.splatWeight += k.splatWeight;
    r.splatsTotal += k.splats;
    r.misWeightMin = std::min(r.misWeightMin, k.misWeightMin);
    r.misWeightMax = std::max(r.misWeightMax, k.misWeightMax);
    r.misWeightsOutOfRange += k.misWeightsOutOfRange;
    r.normalization = b[c];
    r.normalizationHistory.push_back(b[c]);
    double size = 0.0;
    for (const auto& w : m.units) size += w->replicas.adaptiveSize(c).size;
    r.mutationSize = size / unitCount;
  }
  for (int i = 0; i < last; ++i) {
    ExchangeReport& r = stats_.exchanges[i];
    const ExchangeCounters& k = pooled.exchange[enabled[i]];
    r.attemptsIteration = k.attempts;
    r.acceptsIteration = k.accepts;
    r.attemptsTotal += k.attempts;
    r.acceptsTotal += k.accepts;
  }
  stats_.phaseIteration = phase;
  const HashGridStats& g = m.grid.stats();
  stats_.grid = {g.levels, g.topLevel, g.cellSize,
                 g.points ? double(g.insertions) / double(g.points) : 0.0, g.tableSize};
  stats_.phaseTotal.cameraPass += phase.cameraPass;
  stats_.phaseTotal.gridBuild += phase.gridBuild;
  stats_.phaseTotal.chainSetup += phase.chainSetup;
  stats_.phaseTotal.lightPass += phase.lightPass;
  stats_.phaseTotal.filmUpdate += phase.filmUpdate;
  return true;
}

IterationProgress PhotonIntegrator::runningEstimate(double fraction,
                                                    const std::vector<int>& enabled) const {
  const Impl& m = *impl_;
  ReplicaCounters pooled;
  for (const auto& k : m.units) pooled.merge(k->counters);
  const ChainScales scales = chainScales(pooled, enabled);
  const size_t pixels = points_.size();
  // Called at a merge, when the sums hold every path the counters count but the lazy splats'
  // pending weights (at most the current state of each chain per unit, a few samples' weight
  // against the thousands counted in N_c: the preview is that much darker, the iteration's image
  // is not): Φ̂ is already per traced path (b_c/N_c over the samples so far); M_j grows with the
  // pass, so it is extrapolated to the whole pass for the radius schedule.
  std::vector<dvec3> phiHat(pixels, dvec3(0.0));
  std::vector<double> photons(pixels, 0.0);
  const double toWhole = fraction > 0.0 ? 1.0 / fraction : 0.0;
  forEachPixel(m.arena, pixels, [&](size_t j) {
    for (int c : enabled) phiHat[j] += scales.scale[c] * dvec3(m.acc.phi[c][j]);
    photons[j] = double(m.acc.photons[j]) * toWhole;
  });
  IterationProgress p;
  p.fraction = fraction;
  p.radiance = film_.tentativeRadiance(phiHat, photons, double(settings_.photonsPerIteration),
                                       settings_.alpha, points_.direct);
  return p;
}

}  // namespace quartet

#include "integrator/photon_integrator.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

#include "integrator/for_each_stream.h"
#include "integrator/photon_integrator_impl.h"
#include "metrics/cost_profile.h"

namespace quartet {
namespace {

constexpr uint64_t kReplicaStream = 0x5245504c;  // "REPL"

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

}  // namespace

std::string validatePhotonSettings(const PhotonSettings& s) {
  if (s.width < 1 || s.height < 1) return "image size must be positive";
  if (s.photonsPerIteration < 1)
    return "light paths per iteration M (--photons) must be at least 1";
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

PhotonIntegrator::Impl::Impl(int threads)
    : arena(threads > 0 ? threads : tbb::task_arena::automatic), chunkPaths(kFirstChunkPaths) {}

bool PhotonIntegrator::Impl::runLightPass(
    uint64_t photonsPerIteration, Progress& progress,
    const std::function<IterationProgress(double)>& estimate) {
  const int unitCount = static_cast<int>(units.size());
  auto unitBudget = [&](int u, uint64_t paths) {
    return paths / unitCount + (static_cast<uint64_t>(u) < paths % unitCount ? 1 : 0);
  };
  const std::atomic<bool>* cancel = progress.cancelFlag();
  const bool inPieces = progress.watched() || progress.cancellable();
  const double period = progress.period() > 0.0 ? progress.period() : 0.5;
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
  uint64_t done = 0, chunkEnd = std::min(photonsPerIteration, chunkPaths);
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
      if (done >= photonsPerIteration) break;
      chunkEnd = std::min(photonsPerIteration, done + chunkPaths);
      if (progress.due()) progress.show(estimate(double(done) / double(photonsPerIteration)));
    }
  }
  if (inPieces && pathsPerSecond > 0.0) lastPathsPerSecond = pathsPerSecond;
  return true;
}

PhotonIntegrator::PhotonIntegrator(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                                   std::string_view method, const PhotonSettings& settings)
    : scene_(scene),
      bvh_(bvh),
      camera_(camera),
      settings_(settings),
      method_(findPhotonMethod(method)),
      film_(settings.width, settings.height),
      impl_(std::make_unique<Impl>(settings.threads)) {
  if (!method_) throw std::invalid_argument("unknown photon method '" + std::string(method) + "'");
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
  stats_.method = std::string(method_->name);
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

ProgressiveStats PhotonIntegrator::progressiveStats() const {
  ProgressiveStats s;
  s.iterations = stats_.iterations;
  s.paths = stats_.lightPaths;
  s.droppedNonFinite = stats_.droppedNonFinite;
  s.photon = &stats_;
  return s;
}

std::vector<float> PhotonIntegrator::sampleCounts() const {
  const auto pixels = film_.pixels();
  std::vector<float> n(pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) n[i] = static_cast<float>(pixels[i].n);
  return n;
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

// The iteration of method.md §2 as a spine of steps (photon_iteration_steps.cpp, in this order).
// The steps that can take long (camera pass, probe, seeding, light pass) talk to the watcher only
// through progress.
bool PhotonIntegrator::runIteration(const IterationControl* control) {
  const auto start = Clock::now();
  Progress progress(control, start);
  PhaseSeconds phase;
  if (impl_->acc.photons.size() != pixelCount()) allocateSums();  // releaseWorkingMemory freed them

  // 1. Camera pass (method.md §2.1); the first iteration also sets r_0.
  markPhase(CostComponent::CameraPass);
  const int directSamples =
      settings_.directSamples > 0 ? settings_.directSamples : impl_->autoDirectSamples;
  // Cancelled (here and below): the caller drops this integrator's state.
  if (!traceMeasurementPoints(directSamples, progress)) return false;
  if (!film_.radiiInitialized() && !initializeRadii(progress)) return false;
  phase.cameraPass = since(start);

  // 2. Range search over the points with their current radii.
  markPhase(CostComponent::GridBuild);
  auto t = Clock::now();
  buildGrid();
  phase.gridBuild = since(t);

  // 3. Per-point importances (method.md §2.3, §3.1).
  markPhase(CostComponent::Importances);
  t = Clock::now();
  const PointSums points = computeImportances();

  // 4. Re-evaluate stored states against the new points (§7.2); seed chains that have never had a
  // visible state (§7.1).
  markPhase(CostComponent::Seeding);
  beginChainIteration();
  if (!seedChains(progress)) return false;

  // 5. Light pass: M traced light paths, all chains together.
  const std::vector<int> enabled = enabledChains();
  beginLightPass(enabled);
  phase.chainSetup = since(t);
  markPhase(CostComponent::LightPass);
  t = Clock::now();
  if (!traceLightPass(enabled, progress)) return false;
  phase.lightPass = since(t);

  // 6. Normalizations (seed Alg. 4) and the chains' images combined (seed Eq. 2).
  markPhase(CostComponent::FilmUpdate);
  t = Clock::now();
  const PassTotals pass = poolPassCounters();
  const std::array<double, kChainCount> b = combineChains(pass.chains, enabled);

  // 7. SPPM update (method.md §2.7); 8. the D_uni estimate for the next iteration.
  updateFilm(b);
  phase.filmUpdate = since(t);
  planDirectSamples(points.valid, pass.paths.vertices);

  markPhase(CostComponent::Other);
  ++impl_->iteration;  // the next camera pass's random stream
  recordStatistics(points, pass, b, enabled, phase, directSamples, since(start));
  return true;
}

}  // namespace quartet

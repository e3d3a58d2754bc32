// The steps of PhotonIntegrator::runIteration (photon_integrator.cpp), in the order it runs them,
// then the previews they show.
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <span>

#include "integrator/for_each_pixel.h"
#include "integrator/for_each_stream.h"
#include "integrator/photon_integrator.h"
#include "integrator/photon_integrator_impl.h"
#include "integrator/shared_settings.h"
#include "metrics/cost_profile.h"

namespace quartet {
namespace {

// Shadow rays per light-pass vertex (PhotonPassCounters::vertices) for automatic direct samples:
// the camera pass was ~1% of an iteration with one sample per point; a tenth buys direct light a
// few samples per point per iteration at 128² without taking much from the photons.
constexpr double kDirectRayShare = 0.1;

// Seeding previews its candidates' photons through the same logs, merged after each piece.
constexpr int kMaxPreviewSeedsPerThread = 2048;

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

// Sums over the pixels by a deterministic reduction (the same association whatever the thread
// count), so the means, and the chains' targets, do not depend on scheduling.
template <typename Sums, typename Body>
Sums reducePixels(tbb::task_arena& arena, size_t pixels, Body&& body) {
  return arena.execute([&] {
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<size_t>(0, pixels, 4096), Sums{},
        [&](const tbb::blocked_range<size_t>& r, Sums sums) {
          for (size_t j = r.begin(); j != r.end(); ++j) body(j, sums);
          return sums;
        },
        [](Sums a, const Sums& b) {
          a.join(b);
          return a;
        });
  });
}

}  // namespace

// Step 1 (method.md §2.1): the measurement points with their direct and emitted light. Before the
// first iteration lands the viewer has nothing to show but this, a useful image of the scene
// within the camera pass's time, shown as the pass goes (the pixels not yet traced black) when it
// takes longer than a refresh.
bool PhotonIntegrator::traceMeasurementPoints(int directSamples, Progress& progress) {
  CameraPassSettings cs;
  copyImageSettings(settings_, cs);
  cs.directLight = settings_.direct;
  cs.directSamples = directSamples;
  cs.footprints = !film_.radiiInitialized();
  const bool showDirect = progress.watched() && film_.iterations() == 0;
  CameraPassBetween between;
  if (showDirect || progress.cancellable())
    between = [&](double fraction) {
      if (progress.cancelled()) return false;
      if (showDirect && progress.due()) progress.show(directImage(fraction));
      return true;
    };
  if (!traceCameraPass(scene_, bvh_, camera_, cs, impl_->iteration, impl_->arena, &points_,
                       between))
    return false;
  if (showDirect) progress.show(directImage(1.0));
  return true;
}

// Step 1, first iteration: r_0 = s0 × the pixel footprint when s0 is given, else the uniform
// probe's radii (initial_radius.h). The probe costs up to one uniform light pass, so when watched
// or cancellable it runs in pieces too, showing its own photons' image as it goes.
bool PhotonIntegrator::initializeRadii(Progress& progress) {
  Impl& m = *impl_;
  const float s0 = settings_.radiusScale;
  if (s0 > 0.f) {
    stats_.radiusScale = s0;
    film_.initializeRadii(points_.footprintRadii(), s0);
  } else {
    ProbePieces pieces;
    pieces.period = progress.period();
    pieces.wantImage = progress.watched();
    pieces.between = [&](double fraction, const std::vector<float>* image) {
      if (progress.cancelled()) return false;
      if (progress.due()) {
        IterationProgress p;
        p.fraction = fraction;
        p.probing = true;
        p.radiance = image ? *image : directImage(1.0).radiance;
        progress.show(p);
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
        progress.controlled() ? &pieces : nullptr, &buffers);
    if (probe.cancelled) return false;
    stats_.radiusScale = probe.scale;
    stats_.radiusScaleAutomatic = true;
    stats_.probeMedianPhotons = probe.medianPhotons;
    film_.initializeRadii(probe.radius, 1.f);
  }
  points_.releaseFootprints();
  return true;
}

// Step 2: r_j lives in the points' keys (float: the film keeps the double), which the grid and
// every step after it read for it.
void PhotonIntegrator::buildGrid() {
  Impl& m = *impl_;
  forEachPixel(m.arena, pixelCount(), [&](size_t j) {
    points_.keys[j].setRadius(static_cast<float>(film_.pixels()[j].radius),
                              points_.points[j].curvature);
  });
  m.grid.build(points_, m.arena);
}

// Step 3 (method.md §2.3, §3.1): I_2 = σ_S and I_3 = σ_S σ_D, each over its mean. A_j = π r_j²
// (0 at invalid points) waits in importanceS until σ_S replaces it, D_uni in importanceSD until
// σ_S σ_D does: no per-pixel scratch of their own.
PhotonIntegrator::PointSums PhotonIntegrator::computeImportances() {
  Impl& m = *impl_;
  const size_t pixels = pixelCount();
  m.importanceS.resize(pixels);
  m.importanceSD.resize(pixels);
  forEachPixel(m.arena, pixels, [&](size_t j) { m.importanceS[j] = m.importanceSD[j] = 0.f; });
  OverwriteVector<float>& area = m.importanceS;
  const PointSums points = reducePixels<PointSums>(m.arena, pixels, [&](size_t j, PointSums& sums) {
    const HitKey& key = points_.keys[j];
    if (!key.valid) return;
    area[j] = kPi * key.radius * key.radius;
    sums.areaMax = glm::max(sums.areaMax, area[j]);
    sums.radius += key.radius;
    ++sums.valid;
  });
  const float areaMax = points.areaMax;
  float dMax = 0.f;
  const bool haveDensity = method_->chains[3] && clusterDensities(&dMax);
  const OverwriteVector<float>& density = m.importanceSD;
  const PointSums sigma = reducePixels<PointSums>(m.arena, pixels, [&](size_t j, PointSums& sums) {
    if (!(area[j] > 0.f)) return;
    const float sigmaS = 1.f / (area[j] / areaMax + settings_.epsilonS);
    const float sigmaD = haveDensity ? 1.f / (density[j] / dMax + settings_.epsilonD)
                                     : 1.f;  // iteration 1: I_3 = σ_S
    m.importanceS[j] = sigmaS;
    m.importanceSD[j] = sigmaS * sigmaD;
    sums.s += sigmaS;
    sums.sd += double(sigmaS) * sigmaD;
  });
  const double meanS = points.valid ? sigma.s / points.valid : 1.0;
  const double meanSD = points.valid ? sigma.sd / points.valid : 1.0;
  forEachPixel(m.arena, pixels, [&](size_t j) {
    m.importanceS[j] = static_cast<float>(m.importanceS[j] / meanS);
    m.importanceSD[j] = static_cast<float>(m.importanceSD[j] / meanSD);
  });
  // Last iteration's b^(p) referred to last iteration's means; bring them to this one's scale.
  if (m.previousMeanS > 0.0) m.previousNorm[2] *= m.previousMeanS / meanS;
  if (m.previousMeanSD > 0.0) m.previousNorm[3] *= m.previousMeanSD / meanSD;
  m.previousMeanS = meanS;
  m.previousMeanSD = meanSD;
  return points;
}

// Step 3, L3's methods: D_uni at every point (method.md §3.1) into importanceSD, read from the
// density clusters at the points that importanceS's areas mark valid. The hierarchy is built
// once, over the first iteration's points (the paper builds it up front); later points find
// their leaf by position. False while no cluster has a density (the first iteration).
bool PhotonIntegrator::clusterDensities(float* dMax) {
  Impl& m = *impl_;
  const size_t pixels = pixelCount();
  m.validPoint.resize(pixels);
  forEachPixel(m.arena, pixels, [&](size_t j) { m.validPoint[j] = m.importanceS[j] > 0.f; });
  if (settings_.clusterSpace == ClusterSpace::Image && m.clusterKeys.empty())
    m.clusterKeys = DensityClusters::imageKeys(settings_.width, settings_.height);
  const KeyView keys = settings_.clusterSpace == ClusterSpace::World
                           ? KeyView(&points_.keys[0].p, sizeof(HitKey), pixels)
                           : KeyView(m.clusterKeys);
  if (!m.clusters.built()) m.arena.execute([&] { m.clusters.build(keys, m.validPoint); });
  m.arena.execute([&] { m.clusters.assign(keys, m.validPoint); });
  if (m.acc.splats.size() != m.clusters.nodeCount()) m.acc.allocateDensity(m.clusters.nodeCount());
  m.acc.leafOf = m.clusters.leaves();
  for (auto& k : m.units) k->evaluator.log().setNodes(m.clusters.nodeCount());
  return m.arena.execute([&] { return m.clusters.densities(m.importanceSD, dMax); }) && *dMax > 0.f;
}

// Step 4: every unit's evaluator takes this iteration's points, importances and cleared sums;
// from the second iteration on, the chains' stored states are re-evaluated against them (§7.2).
void PhotonIntegrator::beginChainIteration() {
  Impl& m = *impl_;
  PhotonPassContext& ctx = m.ctx = PhotonPassContext{};
  ctx.scene = &scene_;
  ctx.bvh = &bvh_;
  ctx.points = &points_;
  ctx.grid = &m.grid;
  ctx.importanceS = m.importanceS;
  ctx.importanceSD = m.importanceSD;
  ctx.maxDepth = settings_.maxDepth;
  ctx.minDepth = minPhotonDepth(settings_.direct);
  if (m.acc.density()) ctx.densityLeaf = m.acc.leafOf;
  m.acc.clear(m.arena);
  forEachStream(m.arena, static_cast<int>(m.units.size()), [&](int u) {
    ReplicaUnit& k = *m.units[u];
    k.evaluator.beginIteration(&ctx, m.iteration);
    k.evaluator.setCountingPhotons(false);
    k.counters = {};
    k.seedSums = {};
    k.seedCandidates = 0;
    k.reservoir = {};
    if (m.iteration > 0) k.replicas.reevaluate(k.evaluator);
  });
}

// Step 4: chains that have never had a visible state are seeded (§7.1), and their b estimated
// from the same candidates. Only the MCMC methods seed: one unit per thread (replicaUnitCount).
// Seeding costs about a uniform light pass, so it runs in pieces when watched or cancellable,
// the candidates' uniform photons shown as a one-iteration image (then cleared from chain 0's
// sums).
bool PhotonIntegrator::seedChains(Progress& progress) {
  Impl& m = *impl_;
  bool needSeed = false;
  for (int c = 1; c < kChainCount; ++c)
    needSeed |= method_->chains[c] && !(m.previousNorm[c] > 0.0);
  if (needSeed) {
    const int unitCount = static_cast<int>(m.units.size());
    const int candidatesPerUnit = (settings_.seedCandidates + unitCount - 1) / unitCount;
    const bool preview = progress.watched();
    double seedsPerSecond = 0.0;
    for (int done = 0; done < candidatesPerUnit;) {
      int target = candidatesPerUnit;
      if (progress.controlled()) {
        // Half a period, as the probe's pieces (initial_radius.cpp).
        const double piece =
            seedsPerSecond > 0.0 ? seedsPerSecond * 0.5 * progress.period() / unitCount : 64.0;
        target = std::min(candidatesPerUnit, done + std::max(64, int(piece)));
      }
      if (preview) target = std::min(target, done + kMaxPreviewSeedsPerThread);
      const auto pieceStart = Clock::now();
      forEachStream(m.arena, unitCount, [&](int u) {
        ReplicaUnit& k = *m.units[u];
        k.replicas.seed(k.evaluator, target - done, &k.seedSums, &k.reservoir, preview);
        k.seedCandidates = target;
      });
      const double seconds = since(pieceStart);
      if (seconds > 0.0) seedsPerSecond = double(target - done) * unitCount / seconds;
      done = target;
      if (preview) m.mergeLogs();  // the preview's order does not matter: it is cleared
      if (progress.cancelled()) return false;
      if (preview && done < candidatesPerUnit && progress.due())
        progress.show(seedingImage(double(done) * unitCount));
    }
    if (preview) m.acc.clear(m.arena);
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
  return true;
}

// L0 and the chains the method runs, in order: the replica ladder.
std::vector<int> PhotonIntegrator::enabledChains() const {
  std::vector<int> enabled;
  for (int c = 0; c < kChainCount; ++c)
    if (c == 0 || method_->chains[c]) enabled.push_back(c);
  return enabled;
}

// Step 5: M traced light paths, all chains together, as the seed paper's code counts its pass
// (../shared/peer: "10^5 traced light paths per pass (all chains together)"), so an iteration
// costs about the same whichever method runs and every method shrinks its radii and averages its
// direct light over the same number of iterations per traced path. A round of seed Alg. 1 traces
// tracedPathsPerRound paths; the rounds are split over the units' independent replica sets.
// N_c for the MIS weights is planned before the pass: last iteration's rounds (RAPT's schedule
// makes a round's cost depend on the visible fraction), else the nominal count. Any positive N_c
// keep the weights a partition of unity (seed, after Alg. 5).
void PhotonIntegrator::beginLightPass(const std::vector<int>& enabled) {
  Impl& m = *impl_;
  const int last = static_cast<int>(enabled.size()) - 1;
  const double R = m.lastRounds > 0
                       ? double(m.lastRounds)
                       : double(roundsPerIteration(*method_, settings_.photonsPerIteration));
  ChainMisContext& mis = m.mis = ChainMisContext{};
  mis.heuristic = settings_.mis.value_or(method_->mis);
  for (int i = 0; i <= last; ++i) {
    const int c = enabled[i];
    const bool middle = i > 0 && i < last && last >= 2;
    if (method_->splats[c]) mis.samples[c] = middle ? R / (last - 1) : R;
    mis.previousNorm[c] = m.previousNorm[c];
  }
  // Ψ's own MIS over the chains that feed D_uni (method.md §3.1: L0–L2, L3's weight 0).
  m.densityMis = mis;
  for (int c = PhotonEvaluator::kDensityChains; c < kChainCount; ++c) m.densityMis.samples[c] = 0.0;
  for (auto& k : m.units) {
    k->evaluator.setCountingPhotons(true);
    k->replicas.beginPass(m.mis, m.densityMis, &k->counters);
  }
}

// Step 5: the rounds (Impl::runLightPass), with a running estimate at merges when watched; then
// each chain's pending lazy splat is flushed into the sums.
bool PhotonIntegrator::traceLightPass(const std::vector<int>& enabled, Progress& progress) {
  Impl& m = *impl_;
  if (!m.runLightPass(settings_.photonsPerIteration, progress,
                      [&](double fraction) { return runningEstimate(fraction, enabled); }))
    return false;
  for (auto& k : m.units) {
    k->replicas.finishPass(k->evaluator);
    k->rounds = k->replicas.passRounds();
  }
  m.mergeLogs();  // the lazy splats finishPass flushed
  return true;
}

// The units' counters pooled; their rounds plan the next pass's N_c (beginLightPass).
PhotonIntegrator::PassTotals PhotonIntegrator::poolPassCounters() {
  Impl& m = *impl_;
  PassTotals pass;
  m.lastRounds = 0;
  for (const auto& k : m.units) {
    m.lastRounds += k->rounds;
    pass.chains.merge(k->counters);
    pass.paths.merge(k->evaluator.counters());
  }
  return pass;
}

// Step 6: b and b_c/N_c from the pooled counters (chainScales). Φ̂ = Σ_c b_c/N_c Φ_c goes into
// chain 0's buffer and Ψ = Σ_c b_c/N_c Ψ_c into chain 0's halves, in place: one iteration's sums
// need no second set of buffers. Each chain's share is kept apart while chain images are on.
std::array<double, kChainCount> PhotonIntegrator::combineChains(const ReplicaCounters& pooled,
                                                                const std::vector<int>& enabled) {
  Impl& m = *impl_;
  const size_t pixels = pixelCount();
  const ChainScales scales = chainScales(pooled, enabled);
  const std::array<double, kChainCount>& scale = scales.scale;
  const bool chainImages = settings_.chainImages;
  if (chainImages) {
    m.phiChain.resize(kChainCount);
    for (auto& p : m.phiChain) p.assign(pixels, dvec3(0.0));
  } else {
    m.phiChain = {};
    film_.dropChainImages();
  }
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
  return scales.b;
}

// Steps 7–8: the SPPM update (method.md §2.7) with N_ref = M; the D_uni sums for the next
// iteration's density; b kept as the next iteration's b^(p) where it is known.
void PhotonIntegrator::updateFilm(const std::array<double, kChainCount>& b) {
  Impl& m = *impl_;
  const size_t pixels = pixelCount();
  const double M = static_cast<double>(settings_.photonsPerIteration);
  PhotonAccumulators& acc = m.acc;
  const auto perChain = m.phiChain.empty() ? std::span<const std::vector<dvec3>>()
                                           : std::span<const std::vector<dvec3>>(m.phiChain);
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
}

// The next iteration's automatic direct-light effort, tied to this light pass's effort
// (kDirectRayShare).
void PhotonIntegrator::planDirectSamples(uint64_t validPoints, uint64_t lightPassVertices) {
  if (validPoints == 0) return;
  const double share = kDirectRayShare * double(lightPassVertices) / double(validPoints);
  impl_->autoDirectSamples = static_cast<int>(std::clamp(std::lround(share), 1l, 64l));
}

// The iteration's counters into stats_: this iteration's values and the running totals.
void PhotonIntegrator::recordStatistics(const PointSums& points, const PassTotals& pass,
                                        const std::array<double, kChainCount>& b,
                                        const std::vector<int>& enabled, const PhaseSeconds& phase,
                                        int directSamples, double seconds) {
  const Impl& m = *impl_;
  const PhotonPassCounters& paths = pass.paths;
  stats_.directSamples = directSamples;
  stats_.iterations = m.iteration;
  stats_.elapsedSeconds += seconds;
  stats_.lightPaths += paths.paths;
  stats_.deposits += paths.deposits;
  stats_.lightPassRays += paths.rays;
  stats_.lastIterationLightPassRays = paths.rays;
  stats_.lastIterationDeposits = paths.deposits;
  stats_.cameraRays += points_.counters.rays;
  stats_.cameraShadowRays += points_.counters.shadowRays;
  stats_.uniformPaths += paths.uniformPaths;
  stats_.uniformVisible += paths.uniformVisible;
  stats_.visibleFraction =
      stats_.uniformPaths ? double(stats_.uniformVisible) / stats_.uniformPaths : 0.0;
  stats_.visiblePathFound = stats_.visiblePathFound || paths.visiblePaths > 0;
  stats_.validPoints = points.valid;
  stats_.meanRadius = points.valid ? points.radius / points.valid : 0.0;
  stats_.droppedNonFinite += paths.droppedNonFinite + points_.counters.droppedNonFinite;
  for (int c = 0; c < kChainCount; ++c) {
    ChainReport& r = stats_.chains[c];
    if (!r.enabled) continue;
    const ChainCounters& k = pass.chains.chain[c];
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
    r.mutationSize = size / double(m.units.size());
  }
  const int last = static_cast<int>(enabled.size()) - 1;
  for (int i = 0; i < last; ++i) {
    ExchangeReport& r = stats_.exchanges[i];
    const ExchangeCounters& k = pass.chains.exchange[enabled[i]];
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
}

// The camera pass's direct and emitted light alone, the first iteration's first image.
IterationProgress PhotonIntegrator::directImage(double fraction) const {
  const size_t pixels = pixelCount();
  IterationProgress p;
  p.directOnly = true;
  p.fraction = fraction;
  p.radiance.resize(3 * pixels);
  for (size_t j = 0; j < pixels; ++j)
    for (int c = 0; c < 3; ++c) p.radiance[3 * j + c] = points_.direct[j][c];
  return p;
}

// The seeding's uniform candidates so far as one SPPM iteration:
// L_j = direct_j + Σ contributions / (π r_j² · candidates).
IterationProgress PhotonIntegrator::seedingImage(double candidates) const {
  const Impl& m = *impl_;
  const size_t pixels = pixelCount();
  IterationProgress p;
  p.fraction = 0.0;
  p.seeding = true;
  p.radiance.assign(3 * pixels, 0.f);
  for (size_t j = 0; j < pixels; ++j) {
    const dvec3 phi(m.acc.phi[0][j]);
    const double r = points_.keys[j].radius, area = kPi * r * r;
    const dvec3 l =
        dvec3(points_.direct[j]) + (area > 0.0 ? phi / (area * candidates) : dvec3(0.0));
    for (int c = 0; c < 3; ++c) p.radiance[3 * j + c] = static_cast<float>(l[c]);
  }
  return p;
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

#include "integrator/initial_radius.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "gather/hash_grid.h"
#include "integrator/for_each_pixel.h"
#include "integrator/for_each_stream.h"
#include "integrator/photon_evaluator.h"

namespace quartet {

namespace {
constexpr uint64_t kProbeStream = 0x50524f42;  // "PROB"
constexpr uint64_t kProbeChunk = 16384;
}  // namespace

OverwriteVector<float> tangentClearance(const EmbreeBvh& bvh, const MeasurementPoints& points,
                                        float maxScale, tbb::task_arena& arena) {
  if (points.footprints.size() != points.size())
    throw std::invalid_argument("tangentClearance: the camera pass kept no footprints");
  OverwriteVector<float> clearance(points.size());  // every element written below
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, points.size(), 1024),
        [&](const tbb::blocked_range<size_t>& r) {
          for (size_t j = r.begin(); j != r.end(); ++j) {
            const HitKey& key = points.keys[j];
            const float fp = points.footprints[j].radius;
            clearance[j] = 0.f;
            if (!key.valid || !(fp > 0.f) || !std::isfinite(fp)) continue;
            const vec3 n = key.facingNormal;  // the camera's side
            const Frame frame = Frame::fromNormal(n);
            const float reach = maxScale * fp;
            const vec3 lifted = offsetRayOrigin(key.p, key.geometricNormal(), n,
                                                points.footprints[j].errorMagnitude) +
                                n * (kClearanceLift * fp);
            float nearest = reach;
            for (int k = 0; k < kClearanceRays; ++k) {
              const float phi = 2.f * kPi * (k + 0.5f) / kClearanceRays;
              Ray ray{lifted, frame.toWorld(vec3(std::cos(phi), std::sin(phi), 0.f)), 0.f, nearest};
              RayHit rh;
              if (bvh.intersect(ray, &rh)) nearest = std::min(nearest, rh.t);
            }
            clearance[j] = nearest;
          }
        });
  });
  return clearance;
}

float cappedRadius(float footprint, float scale, float clearance) {
  return std::max(kMinClearanceScale * footprint, std::min(scale * footprint, clearance));
}

namespace {

// The probe's own discs: kProbeScale footprints, capped by the tangent clearance; the grid built
// over them.
OverwriteVector<float> probeRadii(const OverwriteVector<float>& clearance,
                                  MeasurementPoints* points, HashGrid* grid,
                                  tbb::task_arena& arena) {
  OverwriteVector<float> radius(points->size());
  forEachPixel(arena, points->size(), [&](size_t j) {
    radius[j] = clearance[j] > 0.f
                    ? cappedRadius(points->footprints[j].radius, kProbeScale, clearance[j])
                    : 0.f;
  });
  setKeyRadii(points, radius, arena);
  grid->build(*points, arena);
  return radius;
}

// One evaluator per arena slot, the caller's where it lends them (ProbeBuffers), else new ones
// kept in *owned; each counting photons in ctx.
std::vector<PhotonEvaluator*> probeEvaluators(
    const ProbeBuffers* buffers, int workers, size_t pixels, const PhotonPassContext* ctx,
    std::vector<std::unique_ptr<PhotonEvaluator>>* owned) {
  owned->resize(static_cast<size_t>(workers));
  std::vector<PhotonEvaluator*> evaluators(static_cast<size_t>(workers), nullptr);
  if (buffers && buffers->evaluators.size() == evaluators.size()) evaluators = buffers->evaluators;
  for (int w = 0; w < workers; ++w) {
    PhotonEvaluator*& e = evaluators[static_cast<size_t>(w)];
    if (!e) {
      (*owned)[static_cast<size_t>(w)] = std::make_unique<PhotonEvaluator>(pixels);
      e = (*owned)[static_cast<size_t>(w)].get();
    }
    e->beginIteration(ctx);
    e->setCountingPhotons(true);
  }
  return evaluators;
}

// L_j = direct_j + Σ contributions / (π r_j² · paths so far) (method.md §2.7, one iteration,
// N_e = the paths traced): the image a viewer shows while the probe runs.
std::vector<float> probeImage(const MeasurementPoints& points, const PhotonAccumulators& sums,
                              const OverwriteVector<float>& radius, uint64_t done) {
  const size_t pixels = points.size();
  std::vector<float> image(3 * pixels, 0.f);
  for (size_t j = 0; j < pixels; ++j) {
    const dvec3 phi(sums.phi[0][j]);
    const double area = 3.141592653589793 * double(radius[j]) * radius[j];
    const dvec3 l = dvec3(points.direct[j]) + (area > 0.0 ? phi / (area * done) : dvec3(0.0));
    for (int c = 0; c < 3; ++c) image[3 * j + c] = static_cast<float>(l[c]);
  }
  return image;
}

// Expected photons per iteration of M = photonsPerIteration paths at s0 = 1 (radius = footprint),
// per valid point: the count scales with the disc's area and with M. k(s0) = s0² k(1) =
// photonsPerPoint at the median point gives s0; no photon there gives the largest scale. The
// probe's clearance reached kProbeScale ≥ s0 footprints, so it caps the final discs too.
InitialRadiusProbe chooseScale(const MeasurementPoints& points, const PhotonAccumulators& sums,
                               const OverwriteVector<float>& radius,
                               const OverwriteVector<float>& clearance, uint64_t paths,
                               uint64_t photonsPerIteration, double photonsPerPoint,
                               tbb::task_arena& arena) {
  const size_t pixels = points.size();
  const double perIteration = double(photonsPerIteration) / double(std::max<uint64_t>(paths, 1));
  std::vector<double> perPoint;
  perPoint.reserve(pixels);
  for (size_t j = 0; j < pixels; ++j) {
    if (!(radius[j] > 0.f)) continue;
    const uint64_t count = sums.photons[j];
    const double ratio = double(points.footprints[j].radius) / radius[j];
    perPoint.push_back(double(count) * ratio * ratio * perIteration);
  }
  InitialRadiusProbe out;
  out.probePaths = paths;
  if (!perPoint.empty()) {
    const auto mid = perPoint.begin() + perPoint.size() / 2;
    std::nth_element(perPoint.begin(), mid, perPoint.end());
    out.medianPhotons = *mid;
  }
  const double s =
      out.medianPhotons > 0.0 ? std::sqrt(photonsPerPoint / out.medianPhotons) : kMaxRadiusScale;
  out.scale = static_cast<float>(std::clamp(s, double(kMinRadiusScale), double(kMaxRadiusScale)));
  out.radius.resize(pixels);
  forEachPixel(arena, pixels, [&](size_t j) {
    out.radius[j] = clearance[j] > 0.f
                        ? cappedRadius(points.footprints[j].radius, out.scale, clearance[j])
                        : 0.f;
  });
  return out;
}

}  // namespace

InitialRadiusProbe probeInitialRadius(const Scene& scene, const EmbreeBvh& bvh,
                                      MeasurementPoints* pointsOut, uint64_t photonsPerIteration,
                                      int minDepth, int maxDepth, double photonsPerPoint,
                                      uint64_t seed, tbb::task_arena& arena,
                                      const ProbePieces* pieces, const ProbeBuffers* buffers) {
  const auto start = std::chrono::steady_clock::now();
  MeasurementPoints& points = *pointsOut;
  const size_t pixels = points.size();
  // At most kMaxProbePaths traced; the counts are scaled to an iteration's M paths.
  const uint64_t paths = std::min(photonsPerIteration, kMaxProbePaths);
  const OverwriteVector<float> clearance = tangentClearance(bvh, points, kProbeScale, arena);
  HashGrid ownGrid;
  HashGrid& grid = buffers && buffers->grid ? *buffers->grid : ownGrid;
  const OverwriteVector<float> radius = probeRadii(clearance, &points, &grid, arena);

  PhotonPassContext ctx;
  ctx.scene = &scene;
  ctx.bvh = &bvh;
  ctx.points = &points;
  ctx.grid = &grid;
  OverwriteVector<float> ones(pixels);  // the probe needs no importance; T values are unused
  forEachPixel(arena, pixels, [&](size_t j) { ones[j] = 1.f; });
  ctx.importanceS = ones;
  ctx.importanceSD = ones;
  ctx.maxDepth = maxDepth;
  ctx.minDepth = minDepth;

  const int workers = std::max(1, arena.max_concurrency());
  PhotonAccumulators ownSums;
  PhotonAccumulators& sums = buffers && buffers->accumulators ? *buffers->accumulators : ownSums;
  if (sums.photons.size() != pixels || sums.phi[0].size() != pixels)
    sums.allocate(pixels, {true, false, false, false});
  sums.clear(arena);
  std::vector<std::unique_ptr<PhotonEvaluator>> owned;
  const std::vector<PhotonEvaluator*> evaluators =
      probeEvaluators(buffers, workers, pixels, &ctx, &owned);
  // uniformStreamCount streams, each its own task; photon counts are integers, whichever
  // thread's log carries them, so the radii do not depend on the thread count up to 4 threads.
  const int units = uniformStreamCount(workers);
  std::vector<Rng> rngs;
  for (int u = 0; u < units; ++u)
    rngs.emplace_back(hashIndices(seed, kProbeStream, static_cast<uint64_t>(u)));
  // Unit u's share of the first `total` paths: monotone in total, so the pieces add up to
  // exactly the paths of one piece.
  auto share = [&](int u, uint64_t total) {
    return total / units + (static_cast<uint64_t>(u) < total % units ? 1 : 0);
  };
  auto tracePaths = [&](uint64_t done, uint64_t target) {
    forEachStream(arena, units, [&](int u) {
      // One evaluator per arena slot: a slot runs one task at a time. An arena shared with
      // another outside thread could hand out a slot past max_concurrency().
      const int slot = tbb::this_task_arena::current_thread_index();
      if (slot < 0 || slot >= workers)
        throw std::logic_error("probeInitialRadius: arena slot beyond its concurrency");
      PhotonEvaluator& e = *evaluators[static_cast<size_t>(slot)];
      PrimarySample sample;
      PhotonRecord record;
      // A copy on this thread's stack: the 16-byte generators share cache lines, and writing
      // them in place at every draw made the probe scale 1.33x on two threads.
      Rng rng = rngs[static_cast<size_t>(u)];
      for (uint64_t i = share(u, done); i < share(u, target); ++i) {
        sample.resetUniform();
        e.evaluate(sample, rng, &record);
        if (pieces && pieces->wantImage) e.splat(record, 0, 1.0, 0.0);  // for the image
      }
      rngs[static_cast<size_t>(u)] = rng;
    });
  };
  uint64_t done = 0;
  double pathsPerSecond = 0.0;
  while (done < paths || done == 0) {
    // At most kProbeChunk paths between merges of the threads' logs, whose size follows the
    // paths traced (photon counts are integers: their order of addition does not matter).
    uint64_t target = std::min<uint64_t>(paths, done + kProbeChunk);
    if (pieces) {
      // Half a period at the last piece's rate: the probe's rate swings as its discs fill, and a
      // piece sized to the whole period lasted up to 0.5 s (glass-mirror-room), too long for a
      // viewer that refreshes twice a second.
      const double piece = pathsPerSecond > 0.0 ? pathsPerSecond * 0.5 * pieces->period : 512.0;
      target = std::min<uint64_t>(target, done + std::max<uint64_t>(256, uint64_t(piece)));
    }
    const auto pieceStart = std::chrono::steady_clock::now();
    tracePaths(done, target);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - pieceStart).count();
    if (seconds > 0.0) pathsPerSecond = double(target - done) / seconds;
    done = std::max<uint64_t>(target, 1);
    std::vector<DepositLog*> logs;
    for (PhotonEvaluator* e : evaluators) logs.push_back(&e->log());
    mergeDepositLogs(arena, logs, &sums);
    if (pieces && done < paths && pieces->between) {
      std::vector<float> image;
      if (pieces->wantImage) image = probeImage(points, sums, radius, done);
      if (!pieces->between(double(done) / paths, pieces->wantImage ? &image : nullptr)) {
        InitialRadiusProbe cancelled;
        cancelled.cancelled = true;
        return cancelled;
      }
    }
  }

  // The probe's discs are larger than the iteration's: its logs' capacity is not kept.
  for (PhotonEvaluator* e : evaluators) e->log().release();
  InitialRadiusProbe out = chooseScale(points, sums, radius, clearance, paths, photonsPerIteration,
                                       photonsPerPoint, arena);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace quartet

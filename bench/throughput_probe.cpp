#include "bench/throughput_probe.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>

#include "bench/bench_clock.h"
#include "integrator/path_tracer.h"
#include "sampling/rng.h"
#include "sampling/warp.h"

namespace quartet {

namespace {

// A side runs one step and returns how many units it counted in it.
using Side = std::function<uint64_t()>;

std::vector<ProbeTiming> interleave(const std::vector<Side>& sides, const InterleaveBudget& b) {
  const double start = wallSeconds();
  for (const Side& side : sides) side();
  double slice = 0.0;
  if (b.seconds > 0.0 && !sides.empty())
    slice = std::max(0.0, b.seconds - (wallSeconds() - start)) /
            (static_cast<double>(sides.size()) * std::max(1, b.targetRounds));
  std::vector<ProbeTiming> timings(sides.size());
  for (int round = 1;; ++round) {
    for (std::size_t k = 0; k < sides.size(); ++k) {
      double inRound = 0.0;
      do {
        const double w0 = wallSeconds(), c0 = cpuSeconds();
        timings[k].count += sides[k]();
        const double wall = wallSeconds() - w0;
        timings[k].wallSeconds += wall;
        timings[k].cpuSeconds += cpuSeconds() - c0;
        ++timings[k].steps;
        inRound += wall;
      } while (inRound < slice);
    }
    if (b.maxRounds > 0 && round >= b.maxRounds) break;
    if (b.seconds > 0.0 && wallSeconds() - start >= b.seconds) break;
    if (b.maxRounds <= 0 && b.seconds <= 0.0) break;
  }
  return timings;
}

// The raw side of the ray probe: EmbreeBvh's own scene (the same BVH, instances included),
// traced by a loop of rtcIntersect1 calls only, without the wrapper's validation and hit decoding
// (an alpha-masked scene keeps its filter: the BVH is shared).
// Under an instance Embree 3 reports Ng in the prototype's space, which only turns a bounce
// direction here: the rate, not the image, is what is measured.
class RawEmbreeLoop {
 public:
  RawEmbreeLoop(const EmbreeBvh& bvh, const Camera& camera, int width, int height, int bounces)
      : camera_(camera), width_(width), height_(height), bounces_(bounces), scene_(bvh.handle()) {}
  RawEmbreeLoop(const RawEmbreeLoop&) = delete;
  RawEmbreeLoop& operator=(const RawEmbreeLoop&) = delete;

  // One jittered camera ray per pixel, each followed by up to `bounces` cosine-distributed
  // bounces off the geometric normal; returns the rays traced.
  uint64_t pass() {
    enableFlushToZero();
    uint64_t rays = 0;
    const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        Rng rng(hashIndices(7, pass_, static_cast<uint64_t>(y) * width_ + x));
        const float jx = rng.uniform(), jy = rng.uniform();
        Ray r = camera_.generateRay(vec2((x + jx) / width_, (y + jy) / height_), aspect);
        for (int b = 0; b <= bounces_; ++b) {
          RTCIntersectContext ctx;
          rtcInitIntersectContext(&ctx);
          RTCRayHit rh;
          rh.ray.org_x = r.o.x, rh.ray.org_y = r.o.y, rh.ray.org_z = r.o.z;
          rh.ray.dir_x = r.d.x, rh.ray.dir_y = r.d.y, rh.ray.dir_z = r.d.z;
          rh.ray.tnear = 0.f, rh.ray.tfar = kInfinity, rh.ray.time = 0.f;
          rh.ray.mask = ~0u, rh.ray.id = 0, rh.ray.flags = 0;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(scene_, &ctx, &rh);
          ++rays;
          if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
          vec3 n = glm::normalize(vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
          if (glm::dot(n, r.d) > 0.f) n = -n;
          r.o = r.o + r.d * rh.ray.tfar + n * 1e-4f;
          r.d = Frame::fromNormal(n).toWorld(
              sampleCosineHemisphere(vec2{rng.uniform(), rng.uniform()}));
        }
      }
    ++pass_;
    return rays;
  }

 private:
  Camera camera_;
  int width_, height_, bounces_;
  uint64_t pass_ = 0;
  RTCScene scene_;
};

uint64_t tracedRays(const PathTracer& pt) {
  return pt.stats().rays + pt.stats().shadowRays;
}

// A path-tracer pass as a side: the rays it traced.
Side tracerSide(PathTracer& pt) {
  return [&pt] {
    const uint64_t before = tracedRays(pt);
    pt.renderPass();
    return tracedRays(pt) - before;
  };
}

}  // namespace

RayThroughput measureRayThroughput(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                                   const RayProbeSettings& s) {
  if (s.width < 1 || s.height < 1 || s.bounces < 0)
    throw std::runtime_error("ray probe: image size and bounces must be positive");
  PathTracerSettings ps;
  ps.width = s.width;
  ps.height = s.height;
  ps.threads = 1;
  ps.maxDepth = s.bounces + 1;
  PathTracer tracer(scene, bvh, camera, ps);
  ps.genericKernel = true;
  PathTracer generic(scene, bvh, camera, ps);
  RawEmbreeLoop raw(bvh, camera, s.width, s.height, s.bounces);
  const std::vector<ProbeTiming> t = interleave(
      {[&raw] { return raw.pass(); }, tracerSide(tracer), tracerSide(generic)}, s.budget);
  return RayThroughput{t[0], t[1], t[2]};
}

namespace {

// interleave() with each photon side's light-pass totals over its timed steps (the first call
// of a side is interleave's untimed warm-up).
std::vector<ProbeTiming> interleaveRuns(const PhotonSettings& base,
                                        const std::vector<SceneProbe>& probes,
                                        const InterleaveBudget& budget,
                                        std::vector<LightPassTotals>* lightPasses) {
  std::vector<std::unique_ptr<ProgressiveIntegrator>> runs;
  std::vector<Side> sides;
  lightPasses->assign(probes.size(), {});
  for (std::size_t k = 0; k < probes.size(); ++k) {
    const SceneProbe& p = probes[k];
    PhotonSettings s = base;
    s.threads = p.probe.threads;
    s.chainImages = false;  // nothing here shows them
    runs.push_back(makeIntegrator(*p.scene, *p.bvh, *p.camera, p.probe.method, s));
    const int side = static_cast<int>(k);
    sides.push_back(
        [run = runs.back().get(), totals = &(*lightPasses)[k], warm = true, side]() mutable {
          const uint64_t before = run->progressiveStats().paths;
          setCostSide(warm ? -1 : side);  // the warm-up is not timed, so not sampled either
          run->step();
          setCostSide(-1);
          const ProgressiveStats after = run->progressiveStats();
          if (const PhotonStats* st = after.photon; st && !warm) {
            totals->wallSeconds += st->phaseIteration.lightPass;
            totals->paths += after.paths - before;
            totals->rays += st->lastIterationLightPassRays;
            totals->deposits += st->lastIterationDeposits;
          }
          warm = false;
          return after.paths - before;
        });
  }
  return interleave(sides, budget);
}

}  // namespace

std::vector<ProbeTiming> measureSceneThroughput(const PhotonSettings& base,
                                                const std::vector<SceneProbe>& probes,
                                                const InterleaveBudget& budget) {
  std::vector<LightPassTotals> lightPasses;
  return interleaveRuns(base, probes, budget, &lightPasses);
}

std::vector<MethodThroughput> measureMethodThroughput(const Scene& scene, const EmbreeBvh& bvh,
                                                      const Camera& camera,
                                                      const PhotonSettings& base,
                                                      const std::vector<MethodProbe>& probes,
                                                      const InterleaveBudget& budget) {
  std::vector<SceneProbe> sides;
  for (const MethodProbe& p : probes) sides.push_back({&scene, &bvh, &camera, p});
  std::vector<LightPassTotals> lightPasses;
  const bool sampled = sides.size() <= static_cast<std::size_t>(kCostSides) && startCostSampler();
  std::vector<ProbeTiming> t;
  try {
    t = interleaveRuns(base, sides, budget, &lightPasses);
  } catch (...) {
    if (sampled) stopCostSampler();
    throw;
  }
  if (sampled) stopCostSampler();
  std::vector<MethodThroughput> out;
  for (std::size_t k = 0; k < probes.size(); ++k)
    out.push_back({probes[k], t[k], lightPasses[k],
                   sampled ? costSamples(static_cast<int>(k)) : CostSamples{}});
  return out;
}

}  // namespace quartet

#pragma once
// Throughput of Quartet's kernels, shared by quartet-bench's Performance section,
// quartet-raybench and quartet-photonbench. Every measurement runs its compared sides in one
// process, interleaved round by round in equal time slices, so that load from other processes
// on the shared cores hits all sides alike and their ratios stay meaningful (deps.md pitfall 9);
// CPU time is recorded beside wall time.
#include <cstdint>
#include <string>
#include <vector>

#include "integrator/photon_integrator.h"
#include "metrics/cost_profile.h"
#include "scene/camera.h"
#include "scene/embree_bvh.h"
#include "scene/scene.h"

namespace quartet {

// When an interleaved measurement stops. After one untimed warm-up step per side (seeding,
// first-iteration allocations), rounds are run: in each, every side steps until its time in
// that round reaches the slice (at least one step). Rounds end at maxRounds (when > 0) or once
// `seconds` of wall time have passed since the start, warm-up included (when > 0); with neither
// limit, one round. The slice aims at targetRounds rounds within `seconds`; without a time limit
// a round is one step per side.
struct InterleaveBudget {
  double seconds = 0.0;
  int maxRounds = 0;
  int targetRounds = 8;
};

struct ProbeTiming {
  uint64_t steps = 0;  // timed passes or iterations, warm-up excluded
  uint64_t count = 0;  // rays, light sub-paths or camera paths in those steps
  double wallSeconds = 0.0, cpuSeconds = 0.0;
  double perWallSecond() const { return wallSeconds > 0.0 ? count / wallSeconds : 0.0; }
  double perCpuSecond() const { return cpuSeconds > 0.0 ? count / cpuSeconds : 0.0; }
};

struct RayProbeSettings {
  int width = 256, height = 256;
  int bounces = 4;  // diffuse bounces after the camera ray; the path tracer gets bounces + 1 events
  InterleaveBudget budget;
};

// All three sides on one thread: the figure is per core.
struct RayThroughput {
  ProbeTiming rawEmbree;      // camera rays then cosine bounces, nothing but rtcIntersect1
  ProbeTiming pathTracer;     // NEE + MIS, the kernel specialized to the scene's effects
  ProbeTiming genericKernel;  // the same path tracer compiled for every effect
};

// The raw loop builds its own Embree device and scene the way EmbreeBvh does, so the ratio of
// the path tracer's rate to it is the share of time that goes to shading, sampling and
// bookkeeping rather than to traversal.
RayThroughput measureRayThroughput(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                                   const RayProbeSettings& settings);

struct MethodProbe {
  std::string method;  // "pt" or a photon method
  int threads = 1;
};

// A photon method's light passes alone over the timed iterations (PhotonStats' phase timer and
// counters): what a light sub-path costs without the camera pass, grid and film around it.
struct LightPassTotals {
  uint64_t paths = 0, rays = 0, deposits = 0;
  double wallSeconds = 0.0;
};

// count: light sub-paths of a photon method, camera paths (samples) of the path tracer.
struct MethodThroughput {
  MethodProbe probe;
  ProbeTiming timing;
  LightPassTotals lightPass;  // photon methods only
  // CPU-time samples of the timed iterations per component (metrics/cost_profile.h; shares of
  // timing.cpuSeconds):
  // phases, and within the light pass where each thread was. All zero if the sampler could not
  // run (another one active, more than kCostSides sides).
  CostSamples costs{};
};

// Every probe renders with `base` (the path tracer: its size, depth, seed) but its own method and
// thread count, without chain images; all are alive at once and interleaved. Throws
// std::runtime_error when a method cannot run with these settings.
std::vector<MethodThroughput> measureMethodThroughput(const Scene& scene, const EmbreeBvh& bvh,
                                                      const Camera& camera,
                                                      const PhotonSettings& base,
                                                      const std::vector<MethodProbe>& probes,
                                                      const InterleaveBudget& budget);

// The same for sides that may each render another scene (the bench's effect costs: a scene and
// its copy with one effect stripped), interleaved alike; timings in the order of `sides`.
struct SceneProbe {
  const Scene* scene = nullptr;
  const EmbreeBvh* bvh = nullptr;
  const Camera* camera = nullptr;
  MethodProbe probe;
};
std::vector<ProbeTiming> measureSceneThroughput(const PhotonSettings& base,
                                                const std::vector<SceneProbe>& sides,
                                                const InterleaveBudget& budget);

}  // namespace quartet

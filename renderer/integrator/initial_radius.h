#pragma once
// The initial SPPM radius (method.md §2.1 leaves s0 = 1 × the pixel footprint; measured, at
// the budgets users run s0 decides most of the error — door-ajar's fourchain relMSE after 15 s is
// 0.0485 at s0 = 1 and 0.0213 at 2 — and the best s0 moves with the scene and the resolution). The
// rule, the same for every photon method:
//   r_0(j) = s0 × footprint(j), with s0 chosen so that the *median* valid measurement point
//   expects `photonsPerPoint` uniform photons per iteration of M traced paths.
// A probe of M uniform light paths (chain L0's, whichever method runs; at most kMaxProbePaths,
// the counts scaled by M over the paths traced, so a huge M does not make the first image wait
// for a whole extra pass) counts, per point, the distinct paths that deposit within kProbeScale
// × footprint; the count at s0 is that count × (s0 / kProbeScale)² (locally constant density). The
// median, not the mean, because relMSE weighs every pixel alike and the mean follows the brightest
// patch. s0 is clamped to [kMinRadiusScale, kMaxRadiusScale]. The two ends are the two halves of
// the trade: variance per pixel follows photons per *world* area (the resolution does not change
// it), while the kernel's bias is a blur measured in *pixels* (shadow edges, the beam through a
// door gap, light leaking round thin walls), so s0 never goes below one footprint nor above three.
// On door-ajar at 128² s0 = 3 was best and 6 already 9× worse from leaks (docs/radius.md). Each
// point's radius is then capped by its *tangent clearance*: kClearanceRays rays in its tangent
// plane, lifted kClearanceLift footprints off the surface, find the nearest surface that rises
// beside it (a wall, the door, a box standing on the floor); r_0(j) =
// max(kMinClearanceScale·footprint, min(s0·footprint, clearance)). A disc that reaches past
// such a surface gathers photons from the far side of it (light through walls) or loses area
// off the edge (darkened corners); both are kernel bias, and at 24² door-ajar's mean was 2.5×
// too bright with s0 = 3 and no cap.
#include <tbb/task_arena.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "camera/measurement_points.h"
#include "math/overwrite_allocator.h"
#include "scene/embree_bvh.h"
#include "scene/scene.h"

namespace quartet {

struct InitialRadiusProbe {
  float scale = 1.f;              // the chosen s0
  OverwriteVector<float> radius;  // r_0 per pixel (0 where the point is invalid)
  double medianPhotons = 0.0;  // expected uniform photons per iteration at the median point, s0 = 1
  uint64_t probePaths = 0;
  double seconds = 0.0;
  bool cancelled = false;  // `between` said stop; the other fields are not set
};

// Called between pieces of the probe's light pass with the fraction traced and, when wantImage,
// the probe's own image so far (direct light plus its uniform photons' density estimate with
// the probe's discs: an honest SPPM image of one partial iteration, interleaved RGB); returning
// false stops the probe (cancelled). The pieces last about half `period` each and do not
// change the result: each stream traces the same paths in the same order however the pass is
// cut.
class HashGrid;
class PhotonEvaluator;
struct PhotonAccumulators;
// The integrator's own grid, sums and one evaluator per arena thread, lent to the probe so the
// first iteration does not hold a second set at its peak (the sums and the grid, ~100 B/px).
// The first touch of that memory still happens once, in the probe: the viewer's wait before
// the probe's first photons (~0.6–0.7 s at 512²) did not measurably shorten. Without them the
// probe makes its own.
struct ProbeBuffers {
  HashGrid* grid = nullptr;
  PhotonAccumulators* accumulators = nullptr;  // with photon counts and chain 0's flux
  std::vector<PhotonEvaluator*> evaluators;
};

struct ProbePieces {
  std::function<bool(double fraction, const std::vector<float>* image)> between;
  bool wantImage = false;
  double period = 0.5;
};

inline constexpr float kProbeScale = 4.f;
inline constexpr uint64_t kMaxProbePaths = 100000;  // the default M: defaults probe as before
inline constexpr float kMinRadiusScale = 1.f;
inline constexpr float kMaxRadiusScale = 3.f;
inline constexpr int kClearanceRays = 8;
inline constexpr float kClearanceLift = 0.25f;
inline constexpr float kMinClearanceScale = 0.5f;
static_assert(kProbeScale >= kMaxRadiusScale,
              "the probe's clearance must reach as far as any chosen disc");
// Target photons per point per iteration at the median point, from equal-time runs on
// door-ajar, cornell-spheres and caustic-glass (docs/radius.md).
inline constexpr double kDefaultPhotonsPerPoint = 3.0;

// Per pixel, the distance to the nearest surface beside the point within maxScale × footprint
// (maxScale × footprint when none); 0 for invalid points. Reads the points' footprints.
OverwriteVector<float> tangentClearance(const EmbreeBvh& bvh, const MeasurementPoints& points,
                                        float maxScale, tbb::task_arena& arena);
float cappedRadius(float footprint, float scale, float clearance);

// The points must carry their footprints (CameraPassSettings::footprints); their keys' radii
// are left at the probe's discs (the caller sets the iteration's own before its grid).
// photonsPerIteration: the iteration's M, to which the probe's counts are scaled.
InitialRadiusProbe probeInitialRadius(const Scene& scene, const EmbreeBvh& bvh,
                                      MeasurementPoints* points, uint64_t photonsPerIteration,
                                      int minDepth, int maxDepth, double photonsPerPoint,
                                      uint64_t seed, tbb::task_arena& arena,
                                      const ProbePieces* pieces = nullptr,
                                      const ProbeBuffers* buffers = nullptr);

}  // namespace quartet

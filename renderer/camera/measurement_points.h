#pragma once
// The SPPM camera pass (method.md §2.1): one jittered camera sub-path per pixel per iteration,
// from an independent random stream (never Markov), traced through delta bounces to its first
// non-delta vertex x_j, the pixel's measurement point. The same pass gathers the radiance the
// camera path sees without any photon: emitters seen directly or through the delta bounces
// (the light in a mirror, through glass), and — in NextEvent mode — next-event estimation of
// direct light at x_j.
#include <tbb/task_arena.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "camera/surface_curvature.h"
#include "integrator/path_depth.h"
#include "material/bsdf.h"
#include "math/vec.h"
#include "scene/camera.h"
#include "scene/embree_bvh.h"
#include "scene/scene.h"
#include "scene/surface_hit.h"

namespace quartet {

// Which estimator carries direct light (k = 1 in method.md §1) into the image.
//  NextEvent: one light sample at x_j here; photons need k ≥ 2 (k_min = 2).
//  Photons:   nothing here; every photon counts from k = 1 (k_min = 1).
enum class DirectLight : uint8_t { NextEvent, Photons };

inline constexpr int minPhotonDepth(DirectLight mode) {
  return mode == DirectLight::NextEvent ? 2 : 1;
}

struct CameraPassSettings {
  int width = 256;
  int height = 256;
  uint64_t seed = 1;
  int maxDepth =
      kDefaultMaxDepth;  // scattering events between camera and light, as PathTracerSettings
  DirectLight directLight = DirectLight::NextEvent;
  // Light samples per measurement point for next-event estimation, averaged: more than one
  // lets direct light get its share of the effort whatever an iteration's light pass costs
  // (photon_integrator.cpp chooses it; issue 10 item 4).
  int directSamples = 1;
};

// What a gather, the radius probe and the grid read of x_j's SurfaceHit: 48 bytes instead of
// SurfaceHit's 104 (issue 11: ≤ 300 B per pixel). The BSDFs are isotropic (bsdf.h: one GGX
// alpha), so the shading frame is rebuilt from its normal when a photon is evaluated.
struct PointHit {
  vec3 p{0.f};
  vec3 ng{0.f, 0.f, 1.f};      // geometric normal of the front face (unit)
  vec3 ns{0.f, 0.f, 1.f};      // shading normal, on the same side as ng
  float errorMagnitude = 1.f;  // scale of p's rounding error (math/ray_offset.h)
  uint32_t triangle = 0;
  bool frontFace = true;  // the camera path arrived from the side ng points to
  Frame shading() const { return Frame::fromNormal(ns); }
};

inline PointHit pointHitOf(const SurfaceHit& h) {
  return {h.p, h.ng, h.shading.n, h.errorMagnitude, h.triangle, h.frontFace};
}

// One pixel's measurement point. Everything a gather needs is here, flat, so that a photon
// evaluates f_j without touching the scene's materials.
struct MeasurementPoint {
  PointHit hit;                // x_j: the first non-delta vertex of the camera path
  vec3 wo{0.f};                // unit, from x_j back along the camera path
  BsdfParams bsdf;             // resolved at x_j (textures looked up)
  vec3 weight{0.f};            // W_j: product of the delta bounces' weights (box filter: 1 direct)
  float footprint = 0.f;       // pixel footprint radius at x_j (ray differentials), for r_0
  SurfaceCurvature curvature;  // of x_j's triangle, for the disc kernel's thickness
  uint16_t deltaDepth = 0;     // d_j: delta bounces before x_j
  bool valid = false;          // x_j exists, W_j > 0 and finite, and d_j + 1 ≤ maxDepth
  bool transmits = false;      // bsdf has a transmission lobe (photon_gather.h's side test)
};

struct CameraPassCounters {
  uint64_t valid = 0;           // pixels with a measurement point
  uint64_t escaped = 0;         // camera path left the scene before a non-delta vertex
  uint64_t deltaExhausted = 0;  // only delta vertices within maxDepth (or x_j too deep)
  uint64_t zeroThroughput =
      0;  // W_j = 0 (e.g. total internal reflection absorbed, sampling failed)
  uint64_t droppedNonFinite = 0;  // NaN/inf/negative direct radiance or weight, kept off the image
  uint64_t rays = 0, shadowRays = 0;
};

// One iteration's points, indexed by pixel (row-major, row 0 at the top), sized once.
struct MeasurementPoints {
  int width = 0, height = 0;
  std::vector<MeasurementPoint> points;
  std::vector<vec3> direct;  // emitted (seen directly or through delta bounces) + NEE, × W
  CameraPassCounters counters;

  void resize(int w, int h) {
    width = w;
    height = h;
    points.resize(static_cast<size_t>(w) * h);
    direct.resize(points.size());
  }
  size_t size() const { return points.size(); }
  // Footprints indexed by pixel, 0 where the point is invalid (SppmFilm::initializeRadii).
  std::vector<float> footprints() const {
    std::vector<float> f(points.size(), 0.f);
    for (size_t j = 0; j < points.size(); ++j)
      if (points[j].valid) f[j] = points[j].footprint;
    return f;
  }
};

// The jittered film position ∈ [0,1)² of pixel (x, y)'s camera ray in `iteration`: the first two
// numbers of the pixel's stream (for tests and tools that retrace a camera path).
vec2 cameraPassFilmPosition(uint64_t seed, uint64_t iteration, int x, int y, int width, int height);

// Called between pieces of a camera pass (kCameraPassPieces of them, in tile order) with the
// fraction of the pixels traced, the workers idle; returning false stops the pass, leaving the
// points incomplete. The pieces change no pixel: each pixel's stream is its own.
using CameraPassBetween = std::function<bool(double fraction)>;
inline constexpr int kCameraPassPieces = 16;

// Fills *out for `iteration` (the stream of pixel p depends only on (seed, p, iteration), so the
// result is identical whatever the arena's thread count). Runs inside `arena`. False when
// `between` stopped it.
bool traceCameraPass(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                     const CameraPassSettings& settings, uint64_t iteration, tbb::task_arena& arena,
                     MeasurementPoints* out, const CameraPassBetween& between = {});

}  // namespace quartet

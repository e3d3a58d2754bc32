#pragma once
// The SPPM camera pass (method.md §2.1): one jittered camera sub-path per pixel per iteration,
// from an independent random stream (never Markov), traced through delta bounces to its first
// non-delta vertex x_j, the pixel's measurement point. The same pass gathers the radiance the
// camera path sees without any photon: emitters seen directly or through the delta bounces
// (the light in a mirror, through glass), and — in NextEvent mode — next-event estimation of
// direct light at x_j.
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <vector>

#include "camera/hit_key.h"
#include "camera/surface_curvature.h"
#include "material/bsdf.h"
#include "material/surface_hit.h"
#include "math/overwrite_allocator.h"
#include "math/vec.h"
#include "sampling/path_depth.h"
#include "scene/camera.h"
#include "scene/embree_bvh.h"
#include "scene/scene.h"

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
  // (photon_integrator.cpp chooses it).
  int directSamples = 1;
  // Fill MeasurementPoints::footprints (the first iteration's radius choice needs them).
  bool footprints = false;
};

// One pixel's measurement point is three records, so that each loop reads only what it needs
// and x_j's position and normal are stored once (memory budget: ≤ 300 B per pixel):
//  - HitKey (camera/hit_key.h, 32 B): position, facing normal, radius, d_j and flags — the hit
//    test, the grid and the clusters;
//  - MeasurementPoint (64 B, one cache line): what a photon's contribution reads (below);
//  - PointFootprint (8 B): what the first iteration's radius choice reads, kept only then.
//
// A photon evaluates f_j without touching the scene: the per-hit values (textures looked up)
// are here, the per-material constants in MeasurementPoints::materials. The BSDFs are isotropic
// (bsdf.h: one GGX alpha), so the shading frame is rebuilt from ns.
struct alignas(64) MeasurementPoint {  // aligned: each record in one cache line
  vec3 ns{0.f, 0.f, 1.f};              // shading normal at x_j, on the same side as ng
  vec3 wo{0.f};                        // unit, from x_j back along the camera path
  vec3 weight{0.f};            // W_j: product of the delta bounces' weights (box filter: 1 direct)
  vec3 baseColor{0.f};         // resolveBsdf's textured values at x_j ...
  float alpha = 1.f;           // ... GGX alpha
  SurfaceCurvature curvature;  // of x_j's triangle, for the disc kernel's thickness (setKeyRadii)
  uint16_t metallic = 0;       // ... metallic × 65535 (the texture holds 8 bits)
  uint16_t material = 0;       // index into MeasurementPoints::materials (= Scene::materials)

  Frame shading() const { return Frame::fromNormal(ns); }
};
static_assert(sizeof(MeasurementPoint) == 64);
static_assert(kMaxMaterials - 1 <= UINT16_MAX, "MeasurementPoint::material names any material");

inline uint16_t metallicUnorm(float metallic) {
  return static_cast<uint16_t>(std::lround(std::clamp(metallic, 0.f, 1.f) * 65535.f));
}

struct PointFootprint {
  float radius = 0.f;          // pixel footprint radius at x_j (ray differentials), for r_0
  float errorMagnitude = 1.f;  // scale of x_j's rounding error (math/ray_offset.h)
};
static_assert(sizeof(PointFootprint) == 8);

struct CameraPassCounters {
  uint64_t valid = 0;           // pixels with a measurement point
  uint64_t escaped = 0;         // camera path left the scene before a non-delta vertex
  uint64_t deltaExhausted = 0;  // only delta vertices within maxDepth (or x_j too deep)
  uint64_t zeroThroughput =
      0;  // W_j = 0 (e.g. total internal reflection absorbed, sampling failed)
  uint64_t droppedNonFinite = 0;  // NaN/inf/negative direct radiance or weight, kept off the image
  uint64_t rays = 0, shadowRays = 0;
};

// One iteration's points, indexed by pixel (row-major, row 0 at the top), sized once. The
// camera pass sizes the arrays without initialising them (math/overwrite_allocator.h), so their
// pages are first touched by its workers; resize() gives default records.
struct MeasurementPoints {
  int width = 0, height = 0;
  OverwriteVector<HitKey> keys;
  OverwriteVector<MeasurementPoint> points;
  OverwriteVector<vec3> direct;  // emitted (seen directly or through delta bounces) + NEE, × W
  // Filled when CameraPassSettings::footprints asks (the first iteration), empty otherwise.
  OverwriteVector<PointFootprint> footprints;
  // Scene::materials as BSDF constants (kind, eta, specular): bsdf(j) adds the per-hit values.
  std::vector<BsdfParams> materials;
  CameraPassCounters counters;

  // Every record default-valued (an invalid point, no direct light).
  void resize(int w, int h) {
    width = w;
    height = h;
    const size_t n = static_cast<size_t>(w) * h;
    keys.assign(n, HitKey{});
    points.assign(n, MeasurementPoint{});
    direct.assign(n, vec3(0.f));
  }
  size_t size() const { return keys.size(); }
  bool valid(size_t j) const { return keys[j].valid; }
  BsdfParams bsdf(size_t j) const {
    const MeasurementPoint& m = points[j];
    BsdfParams p = materials[m.material];
    p.baseColor = m.baseColor;
    p.metallic = static_cast<float>(m.metallic) * (1.f / 65535.f);
    p.alpha = m.alpha;
    return p;
  }
  // Footprint radii indexed by pixel, 0 where the point is invalid (SppmFilm::initializeRadii).
  std::vector<float> footprintRadii() const {
    if (footprints.size() != keys.size())
      throw std::logic_error("footprintRadii: the camera pass kept no footprints");
    std::vector<float> f(keys.size(), 0.f);
    for (size_t j = 0; j < footprints.size(); ++j)
      if (keys[j].valid) f[j] = footprints[j].radius;
    return f;
  }
  void releaseFootprints() { OverwriteVector<PointFootprint>().swap(footprints); }
};

// Sets every key's radius r_j = radius[j] and its disc thickness (camera/hit_key.h), in
// parallel inside `arena`: once per iteration, before the grid is built.
void setKeyRadii(MeasurementPoints* points, std::span<const float> radius, tbb::task_arena& arena);

// The jittered film position ∈ [0,1)² of pixel (x, y)'s camera ray in `iteration`: the first two
// numbers of the pixel's stream (for tests and tools that retrace a camera path).
vec2 cameraPassFilmPosition(uint64_t seed, uint64_t iteration, int x, int y, int width, int height);

// Called between pieces of a camera pass (kCameraPassPieces of them, in tile order) with the
// fraction of the pixels traced, the workers idle; returning false stops the pass, leaving the
// points of the tiles not traced invalid and unlit (default records). The pieces change no
// pixel: each pixel's stream is its own.
using CameraPassBetween = std::function<bool(double fraction)>;
inline constexpr int kCameraPassPieces = 16;

// Fills *out for `iteration` (the stream of pixel p depends only on (seed, p, iteration), so the
// result is identical whatever the arena's thread count). Runs inside `arena`. False when
// `between` stopped it.
bool traceCameraPass(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                     const CameraPassSettings& settings, uint64_t iteration, tbb::task_arena& arena,
                     MeasurementPoints* out, const CameraPassBetween& between = {});

}  // namespace quartet

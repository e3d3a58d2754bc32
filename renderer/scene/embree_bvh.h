#pragma once
// The scene's triangles in Embree 3, built once; closest-hit and any-hit queries. Baked geometry
// is one triangle geometry of the top-level scene; each MeshPrototype is a scene of its own, drawn
// by one instance geometry per Scene::instances entry (a two-level BVH). The BVH keeps a pointer
// to the scene when it has alpha-masked materials (its filter reads them).
// Only rtcIntersect1/rtcOccluded1 are used: Debian's Embree has internal assertions on and its
// stream API aborts on large streams (deps.md pitfall 1). Rays are validated here, because an
// invalid ray asserts inside the library.
#include <embree3/rtcore.h>

#include <vector>

#include "material/surface_hit.h"
#include "math/ray_offset.h"
#include "math/vec.h"
#include "scene/load_progress.h"
#include "scene/scene.h"

namespace quartet {

struct RayHit {
  float t = kInfinity;
  uint32_t triangle = 0;            // Scene::triangles index
  uint32_t instance = kNoInstance;  // Scene::instances entry, or baked geometry
  float b1 = 0.f, b2 = 0.f;         // barycentrics of vertices 1 and 2
};

class EmbreeBvh {
 public:
  // progress (may be null) sees the "BVH" phase advance to 1, from Embree's build threads, and
  // can cancel it (LoadCancelled).
  explicit EmbreeBvh(const Scene& scene, const LoadProgress* progress = nullptr);
  ~EmbreeBvh();
  EmbreeBvh(const EmbreeBvh&) = delete;
  EmbreeBvh& operator=(const EmbreeBvh&) = delete;

  bool intersect(const Ray& ray, RayHit* hit) const;
  bool occluded(const Ray& ray) const;

  // The top-level scene, for the bench's raw-Embree loop (bench/throughput_probe.cpp).
  RTCScene handle() const { return scene_; }
  // Wall seconds the constructor took: the load readouts' "BVH" phase.
  double buildSeconds() const { return buildSeconds_; }

  // What the alpha-mask filter of one triangle geometry needs: its primIDs are triangles
  // firstTriangle + primID of the scene.
  struct GeometryData {
    const Scene* scene;
    uint32_t firstTriangle;
  };

 private:
  void build(const Scene& scene, const LoadProgress* progress);
  void release();
  void attachTriangles(RTCScene target, const Scene& scene, uint32_t firstTriangle, uint32_t count,
                       uint32_t firstVertex, uint32_t vertexCount, GeometryData* data);

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<RTCScene> meshScenes_;
  std::vector<GeometryData> geometryData_;   // sized once: filters hold pointers into it
  std::vector<uint32_t> meshFirstTriangle_;  // per instance geometry (ID − 1): its mesh's range
  double buildSeconds_ = 0.0;
};

// Interpolates the hit's attributes where the triangle is drawn (scene/placed_triangle.h). p is
// recomputed from barycentrics (not o + t·d), which keeps it on the triangle's plane to float
// precision, so offsetRayOrigin's small offsets suffice.
SurfaceHit makeSurfaceHit(const Scene& scene, const Ray& ray, const RayHit& hit);

// Ray from a surface point towards dir, offset off the surface (math/ray_offset.h).
inline Ray spawnRay(const SurfaceHit& h, vec3 dir) {
  return Ray{offsetRayOrigin(h.p, h.ng, dir, h.errorMagnitude), dir, 0.f, kInfinity};
}
// Shadow ray between a surface point and a point `to` (on a light), ending just short of it.
inline Ray spawnRayTo(const SurfaceHit& h, vec3 to) {
  vec3 o = offsetRayOrigin(h.p, h.ng, to - h.p, h.errorMagnitude);
  vec3 d = to - o;
  float dist = glm::length(d);
  return Ray{o, d / dist, 0.f, dist * (1.f - kShadowEpsilon)};
}

// The alpha that alphaMode MASK compares with the cutoff at barycentrics (b1, b2) of triangle
// tri: baseColorFactor.a × the base colour texture's alpha.
float maskedAlpha(const Scene& scene, const Material& m, uvec3 tri, float b1, float b2);

// Flush denormals to zero on the calling thread, as Embree recommends for speed.
void enableFlushToZero();

}  // namespace quartet

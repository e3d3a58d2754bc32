#pragma once
// What the transport code knows about a ray–surface intersection.
#include <cstdint>

#include "math/vec.h"

namespace quartet {

// SurfaceHit::instance (and RayHit's) of geometry baked into world space (scene/instances.h).
inline constexpr uint32_t kNoInstance = 0xffffffffu;

struct SurfaceHit {
  vec3 p{0.f};
  vec3 ng{0.f, 0.f, 1.f};  // geometric normal of the front face (unit)
  Frame shading{};         // shading frame; shading.n is on the same side as ng
  vec2 uv0{0.f}, uv1{0.f};
  vec3 vertexColor{1.f};  // COLOR_0 interpolated (1 when the mesh has none)
  float t = 0.f;
  uint32_t triangle = 0;
  uint32_t instance = kNoInstance;  // Scene::instances entry that placed the triangle
  uint32_t material = 0;
  int32_t light = -1;  // emitter index if the triangle emits
  // Scale of p's rounding error, which ray origins are offset by (math/ray_offset.h).
  float errorMagnitude = 1.f;
  bool frontFace = true;  // the ray arrived from the side ng points to
};

}  // namespace quartet

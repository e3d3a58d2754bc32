#pragma once
// A triangle's corners where they are drawn: stored world-space data for baked geometry, the
// prototype's data mapped by its instance otherwise. Every reader of a hit's vertices goes through
// here, so shading, ray differentials, curvature and emitters agree under any transform
// (non-uniform scale and mirroring included).
#include "math/vec.h"
#include "scene/scene.h"

namespace quartet {

struct PlacedTriangle {
  uvec3 index{0};  // into the vertex arrays (uvs, colours)
  vec3 p[3];
  // Unit vertex normals. Under an instance each is mapped and renormalised before any
  // interpolation: a non-uniform scale changes their lengths unequally, and interpolating
  // unequal lengths would bend the shading normal away from the flattened mesh's.
  vec3 n[3];
  // Per corner, a bound on |p| and on its rounding under the transform (|M|·|p_obj| + |t|): what
  // errorMagnitude (math/ray_offset.h) scales ray offsets by.
  vec3 magnitude[3];
  // −1 under a mirroring instance: the front face is −cross(p1 − p0, p2 − p0).
  float facing = 1.f;
};

inline PlacedTriangle placedTriangle(const Scene& scene, uint32_t instance, uint32_t triangle) {
  PlacedTriangle t;
  t.index = scene.triangles[triangle];
  if (instance == kNoInstance) {
    for (int i = 0; i < 3; ++i) {
      t.p[i] = scene.positions[t.index[i]];
      t.n[i] = scene.normals[t.index[i]];
      t.magnitude[i] = t.p[i];
    }
    return t;
  }
  const Instance& in = scene.instances[instance];
  for (int i = 0; i < 3; ++i) {
    const vec3 local = scene.positions[t.index[i]];
    t.p[i] = in.linear * local + in.translation;
    const vec3 n = in.normal * scene.normals[t.index[i]];
    const float len = glm::length(n);
    t.n[i] = len > 0.f ? n / len : n;
    t.magnitude[i] = in.absLinear * glm::abs(local) + glm::abs(in.translation);
  }
  t.facing = in.mirrored ? -1.f : 1.f;
  return t;
}

// The front-face normal (unnormalised, |·| = 2 × area).
inline vec3 frontFaceCross(const PlacedTriangle& t) {
  return t.facing * glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
}

// Scene::lights entry of an emissive triangle as drawn by `instance`, −1 when it does not emit.
inline int32_t lightOfTriangle(const Scene& scene, uint32_t instance, uint32_t triangle) {
  const int32_t slot = scene.triLight[triangle];
  if (instance == kNoInstance || slot < 0) return slot;
  return scene.instances[instance].light;
}

}  // namespace quartet

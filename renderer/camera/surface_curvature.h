#pragma once
// How far a tessellated surface bends away from a triangle's plane, which the disc kernel
// (camera/hit_key.h) must allow for so that curved surfaces keep their photons while flat ones
// reject photons from a parallel surface a wall's thickness away.
#include <algorithm>

#include "math/vec.h"
#include "scene/placed_triangle.h"
#include "scene/scene.h"

namespace quartet {

struct SurfaceCurvature {
  float curvature = 0.f;  // κ ≈ 1/R: largest |n_a − n_b| / |p_a − p_b| over the triangle's edges
  float edge = 0.f;       // its longest edge e
};

// The vertex normals say what surface the mesh approximates: on a UV sphere of radius R they are
// the sphere's normals, so each edge's chord ratio is exactly 1/R; on a flat-shaded or planar
// mesh they agree and κ = 0. (A curvature the normals do not show — flat facets at an angle —
// is the normal-agreement test's business, not the disc's.) Measured on the triangle as drawn: an
// instance's scale changes both R and the edges.
inline SurfaceCurvature triangleCurvature(const Scene& scene, uint32_t instance,
                                          uint32_t triangle) {
  const PlacedTriangle t = placedTriangle(scene, instance, triangle);
  SurfaceCurvature c;
  for (int i = 0; i < 3; ++i) {
    const int a = i, b = (i + 1) % 3;
    const float length = glm::length(t.p[a] - t.p[b]);
    c.edge = std::max(c.edge, length);
    if (length > 0.f) c.curvature = std::max(c.curvature, glm::length(t.n[a] - t.n[b]) / length);
  }
  return c;
}

}  // namespace quartet

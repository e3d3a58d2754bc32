#pragma once
// glTF normal textures: a tangent-space normal per texel (RGB = (n + 1)/2, +X along increasing
// u, +Y towards decreasing v — "up" in the image, glTF's v running down — and +Z the surface
// normal). The tangent frame comes from the triangle's texture coordinates as the map reads them
// (after KHR_texture_transform: dp/du' and −dp/dv', made orthonormal to the interpolated normal),
// which agrees with MikkTSpace on the flat and smoothly parameterized surfaces exporters write and
// keeps mirrored UVs the right way round.
#include <cmath>

#include "material/material.h"
#include "math/vec.h"
#include "scene/placed_triangle.h"
#include "scene/scene.h"

namespace quartet {

// The shading normal ns perturbed by material m's normal texture at the hit's uv (uv0, uv1
// interpolated); ns unchanged where the triangle's uvs are degenerate or the mapped normal would
// fall below the geometric one's side. The tangent frame comes from the triangle as drawn, so an
// instance's scale and mirroring turn the map's normals with the surface.
inline vec3 normalMapped(const Scene& scene, const Material& m, const PlacedTriangle& placed,
                         vec3 ng, vec3 ns, vec2 uv0, vec2 uv1) {
  const uvec3 tri = placed.index;
  const TextureSlot& slot = m.normalTexture;
  if (static_cast<size_t>(slot.texture) >= scene.textures.size()) return ns;
  const std::vector<vec2>& uvs = slot.texCoord == 1 ? scene.uv1 : scene.uv0;
  const vec3 dp1 = placed.p[1] - placed.p[0];
  const vec3 dp2 = placed.p[2] - placed.p[0];
  // The frame of the coordinates the map is looked up at: under KHR_texture_transform the
  // image's +x and "up" turn, scale and mirror with it on the surface, and so do its normals
  // (the offset cancels in the differences).
  auto lookupSpace = [&](vec2 d) {
    return slot.transformed ? vec2(glm::dot(slot.row0, d), glm::dot(slot.row1, d)) : d;
  };
  const vec2 duv1 = lookupSpace(uvs[tri.y] - uvs[tri.x]);
  const vec2 duv2 = lookupSpace(uvs[tri.z] - uvs[tri.x]);
  const float det = duv1.x * duv2.y - duv1.y * duv2.x;
  if (!(std::fabs(det) > 1e-12f)) return ns;
  const vec3 dpdu = (dp1 * duv2.y - dp2 * duv1.y) / det;
  const vec3 dpdv = (dp2 * duv1.x - dp1 * duv2.x) / det;
  vec3 t = dpdu - ns * glm::dot(ns, dpdu);
  const float tLen = glm::length(t);
  if (!(tLen > 0.f) || !std::isfinite(tLen)) return ns;
  t /= tLen;
  vec3 b = -dpdv - ns * glm::dot(ns, -dpdv) - t * glm::dot(t, -dpdv);
  const float bLen = glm::length(b);
  b = bLen > 0.f && std::isfinite(bLen) ? b / bLen : glm::cross(ns, t);
  const vec3 texel = scene.textures[slot.texture].lookup(slot.uv(uv0, uv1));
  vec3 local = 2.f * texel - 1.f;
  local.x *= m.normalScale;
  local.y *= m.normalScale;
  vec3 mapped = t * local.x + b * local.y + ns * local.z;
  const float len = glm::length(mapped);
  if (!(len > 0.f) || !std::isfinite(len)) return ns;
  mapped /= len;
  return glm::dot(mapped, ng) > 0.f ? mapped : ns;
}

}  // namespace quartet

#include "scene/instances.h"

namespace quartet {

Instance makeInstance(const mat4& world, uint32_t mesh) {
  Instance in;
  in.linear = mat3(world);
  in.translation = vec3(world[3]);
  const vec3 c0 = in.linear[0], c1 = in.linear[1], c2 = in.linear[2];
  // The cofactor matrix [c1×c2, c2×c0, c0×c1] is det · (M⁻¹)ᵀ: normals' map up to scale, and
  // still defined when M is singular.
  const mat3 cofactor(glm::cross(c1, c2), glm::cross(c2, c0), glm::cross(c0, c1));
  const float det = glm::dot(c0, cofactor[0]);
  in.mirrored = det < 0.f;
  in.normal = in.mirrored ? -cofactor : cofactor;
  for (int c = 0; c < 3; ++c) in.absLinear[c] = glm::abs(in.linear[c]);
  in.mesh = mesh;
  return in;
}

}  // namespace quartet

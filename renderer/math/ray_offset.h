#pragma once
// Robust ray origins: Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection"
// (Ray Tracing Gems, ch. 6). The offset grows with |p| in float ULPs, so it is scale-invariant
// (no acne at 1e5 units) yet tiny near the origin (no leaks through thin walls or at corners).
#include <bit>

#include "math/vec.h"

namespace quartet {

// Offsets p along the geometric normal ng, to the side that `dir` leaves through.
inline vec3 offsetRayOrigin(vec3 p, vec3 ng, vec3 dir) {
  constexpr float kOrigin = 1.f / 32.f;
  constexpr float kFloatScale = 1.f / 65536.f;
  constexpr float kIntScale = 256.f;
  vec3 n = glm::dot(ng, dir) < 0.f ? -ng : ng;
  vec3 out;
  for (int i = 0; i < 3; ++i) {
    int32_t ofi = static_cast<int32_t>(kIntScale * n[i]);
    int32_t bits = std::bit_cast<int32_t>(p[i]);
    float pi = std::bit_cast<float>(bits + (p[i] < 0.f ? -ofi : ofi));
    out[i] = std::fabs(p[i]) < kOrigin ? p[i] + kFloatScale * n[i] : pi;
  }
  return out;
}

// Shadow-ray length from an offset origin to a target point: shortened by a relative epsilon so
// the ray does not hit the target surface itself.
inline constexpr float kShadowEpsilon = 1e-4f;

}  // namespace quartet

#pragma once
// Robust ray origins: Wächter & Binder, "A Fast and Robust Method for Avoiding Self-Intersection"
// (Ray Tracing Gems, ch. 6). The offset grows with |p| in float ULPs, so it is scale-invariant
// (no acne at 1e5 units) yet tiny near the origin (no leaks through thin walls or at corners).
#include <bit>

#include "math/vec.h"

namespace quartet {

// Offsets p along the geometric normal ng, to the side that `dir` leaves through. `magnitude`
// is the scale of p's rounding error: for a point interpolated on a triangle, the largest
// Σ_j |b_j p_j| over the axes (pbrt-v4's bound on the error of Σ b_j p_j, without its γ; see
// errorMagnitude). The method's near-origin constants assume that scale is 1; taken absolute,
// the 1/65536 offset is 1.5% of a 1e-3-unit room and jumps through its thin walls
// (assets/hard/scale-1e-3 came out 1.1% brighter than scale-1e5), so both are scaled by it.
inline vec3 offsetRayOrigin(vec3 p, vec3 ng, vec3 dir, float magnitude) {
  constexpr float kOrigin = 1.f / 32.f;
  constexpr float kFloatScale = 1.f / 65536.f;
  constexpr float kIntScale = 256.f;
  const float origin = kOrigin * magnitude, floatScale = kFloatScale * magnitude;
  vec3 n = glm::dot(ng, dir) < 0.f ? -ng : ng;
  vec3 out;
  for (int i = 0; i < 3; ++i) {
    int32_t ofi = static_cast<int32_t>(kIntScale * n[i]);
    int32_t bits = std::bit_cast<int32_t>(p[i]);
    float pi = std::bit_cast<float>(bits + (p[i] < 0.f ? -ofi : ofi));
    out[i] = std::fabs(p[i]) < origin ? p[i] + floatScale * n[i] : pi;
  }
  return out;
}

// max over axes of Σ_j |b_j p_j[axis]| for p = b0 p0 + b1 p1 + b2 p2: the rounding error of the
// interpolated point is at most a few float epsilons times this. Never 0, so that a vertex at
// the origin still gets a (tiny) offset.
inline float errorMagnitude(float b0, float b1, float b2, vec3 p0, vec3 p1, vec3 p2) {
  const vec3 m =
      std::fabs(b0) * glm::abs(p0) + std::fabs(b1) * glm::abs(p1) + std::fabs(b2) * glm::abs(p2);
  return glm::max(glm::max(m.x, m.y), glm::max(m.z, 1e-30f));
}

// Shadow-ray length from an offset origin to a target point: shortened by a relative epsilon so
// the ray does not hit the target surface itself.
inline constexpr float kShadowEpsilon = 1e-4f;

}  // namespace quartet

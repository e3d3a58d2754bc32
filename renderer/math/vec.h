#pragma once
// Vector types and the few helpers every part of the renderer uses. GLM supplies the types;
// these free functions keep call sites short and NaN-aware.
#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace quartet {

using glm::dvec3;
using glm::mat3;
using glm::mat4;
using glm::uvec3;
using glm::vec2;
using glm::vec3;
using glm::vec4;

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 0.31830988618379067154f;
inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

inline float luminance(vec3 c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}
inline float maxComponent(vec3 c) {
  return glm::max(c.x, glm::max(c.y, c.z));
}
inline bool isFinite(vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool isBlack(vec3 v) {
  return v.x == 0.f && v.y == 0.f && v.z == 0.f;
}
inline float safeSqrt(float x) {
  return std::sqrt(glm::max(x, 0.f));
}
inline float sqr(float x) {
  return x * x;
}

// Orthonormal basis around a unit normal (Duff et al. 2017, "Building an orthonormal basis,
// revisited"): branchless and continuous except at n.z = -0 exactly.
struct Frame {
  vec3 s, t, n;
  static Frame fromNormal(vec3 n) {
    float sign = std::copysign(1.f, n.z);
    float a = -1.f / (sign + n.z);
    float b = n.x * n.y * a;
    return {vec3(1.f + sign * n.x * n.x * a, sign * b, -sign * n.x),
            vec3(b, sign + n.y * n.y * a, -n.y), n};
  }
  vec3 toLocal(vec3 v) const { return {glm::dot(v, s), glm::dot(v, t), glm::dot(v, n)}; }
  vec3 toWorld(vec3 v) const { return s * v.x + t * v.y + n * v.z; }
};

struct Ray {
  vec3 o;
  vec3 d;
  float tmin = 0.f;
  float tmax = kInfinity;
};

struct Bounds3 {
  vec3 lo{kInfinity};
  vec3 hi{-kInfinity};
  void extend(vec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return !(lo.x <= hi.x); }
  vec3 center() const { return 0.5f * (lo + hi); }
  vec3 diagonal() const { return hi - lo; }
};

}  // namespace quartet

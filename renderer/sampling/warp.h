#pragma once
// Warps from [0,1)^2 to directions and points, each with its density. Densities are over solid
// angle for directions and over area for points.
#include "math/vec.h"

namespace quartet {

inline vec2 sampleConcentricDisk(vec2 u) {
  vec2 o = 2.f * u - vec2(1.f);
  if (o.x == 0.f && o.y == 0.f) return vec2(0.f);
  float r, theta;
  if (std::fabs(o.x) > std::fabs(o.y)) {
    r = o.x;
    theta = (kPi / 4.f) * (o.y / o.x);
  } else {
    r = o.y;
    theta = kPi / 2.f - (kPi / 4.f) * (o.x / o.y);
  }
  return r * vec2(std::cos(theta), std::sin(theta));
}

// Cosine-weighted hemisphere around +z (Malley's method); pdf = cos θ / π.
inline vec3 sampleCosineHemisphere(vec2 u) {
  vec2 d = sampleConcentricDisk(u);
  float z = safeSqrt(1.f - d.x * d.x - d.y * d.y);
  return vec3(d.x, d.y, z);
}
inline float cosineHemispherePdf(float cosTheta) {
  return glm::max(cosTheta, 0.f) * kInvPi;
}

inline vec3 sampleUniformSphere(vec2 u) {
  float z = 1.f - 2.f * u.x;
  float r = safeSqrt(1.f - z * z);
  float phi = 2.f * kPi * u.y;
  return vec3(r * std::cos(phi), r * std::sin(phi), z);
}
inline constexpr float uniformSpherePdf() {
  return 1.f / (4.f * kPi);
}

// Uniform direction in the cone of half-angle acos(cosMax) around +z.
inline vec3 sampleUniformCone(vec2 u, float cosMax) {
  float cosTheta = (1.f - u.x) + u.x * cosMax;
  float sinTheta = safeSqrt(1.f - cosTheta * cosTheta);
  float phi = 2.f * kPi * u.y;
  return vec3(std::cos(phi) * sinTheta, std::sin(phi) * sinTheta, cosTheta);
}
inline float uniformConePdf(float cosMax) {
  return 1.f / (2.f * kPi * (1.f - cosMax));
}

// Barycentrics (b0, b1) uniform over a triangle (Heitz 2019 low-distortion map); b2 = 1-b0-b1.
inline vec2 sampleUniformTriangle(vec2 u) {
  float b0, b1;
  if (u.x < u.y) {
    b0 = u.x / 2.f;
    b1 = u.y - b0;
  } else {
    b1 = u.y / 2.f;
    b0 = u.x - b1;
  }
  return vec2(b0, b1);
}

inline float powerHeuristic(float fPdf, float gPdf) {
  float f = fPdf * fPdf, g = gPdf * gPdf;
  return f + g > 0.f ? f / (f + g) : 0.f;
}

}  // namespace quartet

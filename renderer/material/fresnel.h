#pragma once
// Fresnel reflectance: the exact unpolarised dielectric form for the transmissive kinds and
// Schlick's approximation for the glTF metal and dielectric-layer BRDFs (glTF 2.0 Appendix B).
#include "math/vec.h"

namespace quartet {

// Unpolarised Fresnel reflectance of a smooth dielectric interface (Born & Wolf §1.5.3: the mean
// of the s- and p-polarised amplitude ratios squared). eta = η_inside/η_outside; cosI > 0 means
// the incident direction is on the outside, cosI < 0 on the inside. Returns 1 under total
// internal reflection.
inline float fresnelDielectric(float cosI, float eta) {
  if (cosI < 0.f) {
    eta = 1.f / eta;
    cosI = -cosI;
  }
  cosI = glm::min(cosI, 1.f);
  float sin2T = (1.f - cosI * cosI) / (eta * eta);
  if (sin2T >= 1.f) return 1.f;
  float cosT = safeSqrt(1.f - sin2T);
  float rs = (cosI - eta * cosT) / (cosI + eta * cosT);
  float rp = (eta * cosI - cosT) / (eta * cosI + cosT);
  return 0.5f * (rs * rs + rp * rp);
}

inline float schlickWeight(float cosTheta) {
  float m = glm::clamp(1.f - cosTheta, 0.f, 1.f);
  float m2 = m * m;
  return m2 * m2 * m;
}

// Schlick (1994) with an explicit grazing value, as KHR_materials_specular writes it:
// F = F0 + (F90 − F0)(1 − cos θ)^5.
inline vec3 fresnelSchlick(vec3 f0, vec3 f90, float cosTheta) {
  return f0 + (f90 - f0) * schlickWeight(cosTheta);
}
inline vec3 fresnelSchlick(vec3 f0, float cosTheta) {
  return fresnelSchlick(f0, vec3(1.f), cosTheta);
}

// Refraction of w (pointing away from the surface, w·n > 0) through a surface with normal n;
// eta = η_t/η_i across the crossing. Snell's law in vector form; false under total internal
// reflection.
inline bool refractDirection(vec3 w, vec3 n, float eta, vec3* wt) {
  float cosI = glm::dot(w, n);
  float sin2T = (1.f - cosI * cosI) / (eta * eta);
  if (sin2T >= 1.f) return false;
  float cosT = safeSqrt(1.f - sin2T);
  *wt = -w / eta + (cosI / eta - cosT) * n;
  return true;
}

}  // namespace quartet

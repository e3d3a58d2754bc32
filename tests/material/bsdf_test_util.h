#pragma once
// Shared pieces of the BSDF tests: parameter blocks per kind, directions, and a mean with its
// standard error for Monte Carlo checks.
#include <cmath>
#include <sstream>
#include <string>

#include "material/bsdf.h"

namespace quartet::testing {

inline vec3 sphericalDirection(float cosTheta, float phi) {
  float sinTheta = safeSqrt(1.f - cosTheta * cosTheta);
  return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

inline vec3 directionAtDegrees(float thetaDeg, float phi = 0.3f) {
  return sphericalDirection(std::cos(thetaDeg * kPi / 180.f), phi);
}

// A white (baseColor 1) block of the given kind; roughness is perceptual (alpha = roughness²).
inline BsdfParams whiteParams(MaterialKind kind, float roughness = 0.5f) {
  BsdfParams p;
  p.kind = kind;
  p.baseColor = vec3(1.f);
  p.alpha = glm::max(roughness * roughness, kDeltaAlpha);
  p.metallic =
      kind == MaterialKind::MetalMix ? 0.5f : (kind == MaterialKind::Conductor ? 1.f : 0.f);
  p.eta = 1.5f;
  return p;
}

inline const char* kindName(MaterialKind k) {
  switch (k) {
    case MaterialKind::Diffuse:
      return "Diffuse";
    case MaterialKind::Plastic:
      return "Plastic";
    case MaterialKind::Conductor:
      return "Conductor";
    case MaterialKind::Mirror:
      return "Mirror";
    case MaterialKind::MetalMix:
      return "MetalMix";
    case MaterialKind::SmoothDielectric:
      return "SmoothDielectric";
    case MaterialKind::RoughDielectric:
      return "RoughDielectric";
  }
  return "?";
}

inline std::string describe(const BsdfParams& p, vec3 wo) {
  std::ostringstream s;
  s << kindName(p.kind) << " alpha=" << p.alpha << " eta=" << p.eta << " wo=(" << wo.x << ","
    << wo.y << "," << wo.z << ")";
  return s.str();
}

struct MeanEstimate {
  double sum = 0, sum2 = 0;
  size_t n = 0;
  void add(double v) { sum += v, sum2 += v * v, ++n; }
  double mean() const { return sum / static_cast<double>(n); }
  double stdErr() const {
    return std::sqrt(std::max(0.0, sum2 / n - mean() * mean()) / static_cast<double>(n));
  }
};

}  // namespace quartet::testing

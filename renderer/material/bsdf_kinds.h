#pragma once
// Per-kind BSDF functions behind the switch in bsdf.cpp. Internal to renderer/material/.
//
// Reflection kinds (Diffuse, Plastic, Conductor, MetalMix, Mirror) are two-sided: bsdf.cpp
// mirrors wo into the upper hemisphere (z → −z for both directions) before calling them, so they
// may assume wo.z > 0 and return 0 for wi.z ≤ 0. The dielectric kinds take wo on either side
// (wo.z < 0: the path arrives from inside) and flip the relative IOR themselves.
#include "material/bsdf.h"

namespace quartet::bsdf_detail {

struct BsdfValue {
  vec3 f{0.f};
  float pdf = 0.f;
};

// Parameters clamped to the ranges the formulas are finite on: alpha ∈ [kDeltaAlpha, 1] for
// the rough kinds, metallic and specularFactor ∈ [0, 1], colours ≥ 0.
BsdfParams sanitized(const BsdfParams& p);

BsdfValue diffuseEval(const BsdfParams& p, vec3 wo, vec3 wi);
bool diffuseSample(const BsdfParams& p, vec3 wo, vec2 u, BsdfSample* out);

BsdfValue plasticEval(const BsdfParams& p, vec3 wo, vec3 wi);
bool plasticSample(const BsdfParams& p, vec3 wo, float uLobe, vec2 u, BsdfSample* out);

BsdfValue conductorEval(const BsdfParams& p, vec3 wo, vec3 wi);
bool conductorSample(const BsdfParams& p, vec3 wo, vec2 u, BsdfSample* out);

BsdfValue metalMixEval(const BsdfParams& p, vec3 wo, vec3 wi);
bool metalMixSample(const BsdfParams& p, vec3 wo, float uLobe, vec2 u, BsdfSample* out);

bool mirrorSample(const BsdfParams& p, vec3 wo, BsdfSample* out);

bool smoothDielectricSample(const BsdfParams& p, vec3 wo, float uLobe, TransportMode mode,
                            BsdfSample* out);

BsdfValue roughDielectricEval(const BsdfParams& p, vec3 wo, vec3 wi, TransportMode mode);
bool roughDielectricSample(const BsdfParams& p, vec3 wo, float uLobe, vec2 u, TransportMode mode,
                           BsdfSample* out);

}  // namespace quartet::bsdf_detail

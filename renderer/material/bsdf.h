#pragma once
// BSDFs without virtual dispatch: a plain parameter block per hit and free functions that switch
// on its kind. Directions are in the local shading frame (z = shading normal) unless a function
// says otherwise; wo points away from the surface towards where the path came from, wi towards
// where it continues (for photons, wo faces the light, wi the next vertex).
#include "material/material.h"
#include "math/vec.h"

namespace quartet {

// Radiance: paths from the camera (wo is toward the camera). Importance: photons from lights
// (adjoint BSDF: no 1/η² radiance scaling on refraction, shading-normal correction applied by
// the world-space wrapper).
enum class TransportMode : uint8_t { Radiance, Importance };

enum BsdfLobe : uint8_t {
  kLobeReflection = 1 << 0,
  kLobeTransmission = 1 << 1,
  kLobeDiffuse = 1 << 2,
  kLobeGlossy = 1 << 3,
  kLobeSpecular = 1 << 4,  // a delta distribution
};

// Per-hit parameters after texture lookup.
struct BsdfParams {
  MaterialKind kind = MaterialKind::Diffuse;
  vec3 baseColor{0.8f};
  float metallic = 0.f;
  float alpha = 1.f;  // GGX alpha, clamped away from 0 for the rough kinds
  float eta = 1.5f;   // ior of the inside over the outside
  float specularFactor = 1.f;
  vec3 specularColor{1.f};
};

struct BsdfSample {
  vec3 wi{0.f};
  vec3 f{0.f};         // BSDF value (not multiplied by cos); for delta lobes, f/pdf is the weight
  float pdf = 0.f;     // solid-angle density; for delta lobes the discrete lobe probability
  uint8_t lobe = 0;    // BsdfLobe bits of the sampled lobe
  float etaRel = 1.f;  // relative IOR crossed (1 for reflection), for Russian roulette scaling
  bool isDelta() const { return (lobe & kLobeSpecular) != 0; }
};

// Union of the lobes a material can produce.
uint8_t bsdfLobes(const BsdfParams& p);
// True when every lobe is a delta distribution (measurement points skip such vertices).
inline bool bsdfIsDeltaOnly(const BsdfParams& p) {
  return p.kind == MaterialKind::Mirror || p.kind == MaterialKind::SmoothDielectric;
}

// f(wo, wi) for non-delta lobes; delta lobes evaluate to 0.
vec3 bsdfEval(const BsdfParams& p, vec3 wo, vec3 wi, TransportMode mode);
// Solid-angle pdf of bsdfSample producing wi (non-delta lobes only).
float bsdfPdf(const BsdfParams& p, vec3 wo, vec3 wi);
// uLobe picks a lobe, u picks the direction: exactly 3 primary coordinates per bounce, as the
// fixed per-vertex layout of method.md §4 needs. Returns false if no direction was produced.
bool bsdfSample(const BsdfParams& p, vec3 wo, float uLobe, vec2 u, TransportMode mode,
                BsdfSample* out);

}  // namespace quartet

#pragma once
// From a scene material and a hit to BSDF values in world space.
//
// The local BSDFs (bsdf.h) live in the shading frame. At a hit whose shading normal ns differs
// from the geometric normal ng, the world-space functions here add the two rules that keep the
// estimators consistent:
//  - Leak rule: whether wi is a reflection or a transmission is judged by ng (wo and wi on the
//    same side of the surface, or not). A direction whose geometric side disagrees with the lobe
//    the shading frame assigns it gets 0, and the sampler reports failure for it, so light never
//    passes through an opaque surface nor reflects off the inside of a glass. Likewise wo must
//    be on the same side of ns and of ng; otherwise the hit is treated as black.
//  - Importance mode (photons, wo toward the light): the adjoint BSDF with shading normals is not
//    the BSDF with its arguments swapped; Veach 1997 Eq. 5.19 multiplies it by
//    |wo·ns| |wi·ng| / (|wo·ng| |wi·ns|). Radiance mode needs no correction.
#include <vector>

#include "material/bsdf.h"
#include "material/material.h"
#include "material/surface_hit.h"
#include "material/texture.h"

namespace quartet {

// Per-hit parameters: baseColor × the baseColor texture (at its TEXCOORD set, through its
// KHR_texture_transform) × the vertex colour COLOR_0; metallic and roughness × the B and G
// channels of the metallic-roughness texture; alpha = max(roughness², kDeltaAlpha) for the
// glossy kinds (roughness² otherwise), eta = ior, the remaining factors copied and clamped to
// their glTF ranges.
BsdfParams resolveBsdf(const Material& m, const std::vector<Texture>& textures, vec2 uv0, vec2 uv1,
                       vec3 vertexColor = vec3(1.f));

// f(wo, wi) |wi·ns| for world directions (unit, pointing away from hit.p), times the Eq. 5.19
// factor in Importance mode; 0 for delta lobes and for directions the leak rule rejects.
vec3 bsdfEvalWorld(const BsdfParams& p, const SurfaceHit& hit, vec3 woW, vec3 wiW,
                   TransportMode mode);
// The same from the geometric normal and the shading frame alone (a measurement point's).
vec3 bsdfEvalWorld(const BsdfParams& p, vec3 ng, const Frame& shading, vec3 woW, vec3 wiW,
                   TransportMode mode);

// Solid-angle density with which bsdfSampleWorld produces wiW (0 where the leak rule rejects wiW,
// which the sampler then never returns), for MIS.
float bsdfPdfWorld(const BsdfParams& p, const SurfaceHit& hit, vec3 woW, vec3 wiW);

struct BsdfWorldSample {
  vec3 wi{0.f};        // world space, unit
  vec3 weight{0.f};    // throughput factor: f |wi·ns| / pdf, or f/pdf for a delta lobe (bsdf.h),
                       // times the Eq. 5.19 factor in Importance mode
  float pdf = 0.f;     // solid-angle density; for a delta lobe its discrete probability
  uint8_t lobe = 0;    // BsdfLobe bits of the sampled lobe
  float etaRel = 1.f;  // η_t/η_i crossed along the path (1 for reflection)
  bool isDelta() const { return (lobe & kLobeSpecular) != 0; }
};

// Samples wi from wo with the 3 primary numbers of bsdfSample. False when no direction was
// produced or the leak rule rejects it; *out is then unspecified.
bool bsdfSampleWorld(const BsdfParams& p, const SurfaceHit& hit, vec3 woW, float uLobe, vec2 u,
                     TransportMode mode, BsdfWorldSample* out);

}  // namespace quartet

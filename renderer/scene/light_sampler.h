#pragma once
// Sampling the scene's emitters, for next-event estimation (a point on a light seen from a
// surface point) and for photon emission (a ray leaving a light). Emitters are chosen by power
// (Scene::lightPower). Every sampler has a matching pdf so MIS weights are consistent.
#include "material/surface_hit.h"
#include "math/vec.h"
#include "scene/scene.h"

namespace quartet {

struct LightLiSample {
  vec3 wi{0.f};      // from the reference point towards the light
  vec3 Li{0.f};      // incident radiance (or intensity/r², irradiance for delta lights)
  vec3 pLight{0.f};  // point on the light; for directional lights a far point along wi
  float pdf = 0.f;   // solid angle density incl. the choice of light; for delta lights the pmf
  bool delta = false;
};

// uLight picks the emitter, u a point on it. False when nothing was sampled (no light, back face).
bool sampleLightLi(const Scene& scene, vec3 ref, float uLight, vec2 u, LightLiSample* out);
// Solid-angle density with which sampleLightLi picks lightHit's point (on emitter lightHit.light)
// from ref. Used for the MIS weight of BSDF-sampled rays that hit an emitter.
float areaLightLiPdf(const Scene& scene, const SurfaceHit& lightHit, vec3 ref);
// Radiance leaving an emissive triangle at hit towards w: one-sided, front face only (glTF).
vec3 areaLightLe(const Scene& scene, const SurfaceHit& hit, vec3 w);
// Radiance of the environment seen along w (a ray that left the scene in direction w); 0 when
// the scene has none.
vec3 environmentLe(const Scene& scene, vec3 w);
// Solid-angle density with which sampleLightLi picks direction w on the environment, the choice
// of light included: the MIS weight of a BSDF-sampled ray that escapes.
float environmentLiPdf(const Scene& scene, vec3 w);

struct LightLeSample {
  vec3 p{0.f};         // origin of the emitted ray
  vec3 n{0.f};         // emitter normal (area lights), 0 for punctual lights
  vec3 dir{0.f};       // direction of the emitted ray
  vec3 beta{0.f};      // Le·|cos θ| / (pmf · pdfPos · pdfDir): the photon's initial throughput
  float pdfPos = 0.f;  // area density (1 for point/spot: a delta position)
  float pdfDir = 0.f;  // solid-angle density (1 for directional: a delta direction)
  float pmf = 0.f;     // probability of choosing this light
  int light = -1;
  // Area lights: scale of p's rounding error, which the ray origin is offset by (ray_offset.h).
  float pErrorMagnitude = 1.f;
};

// Photon emission from 5 primary coordinates [light choice, position 2, direction 2], the fixed
// per-vertex layout of method.md §4.
bool sampleLightLe(const Scene& scene, float uLight, vec2 uPos, vec2 uDir, LightLeSample* out);

// Intensity of a spot light in direction w (unit, pointing away from the light): glTF's
// recommended smooth angular attenuation, t² with t = clamp((cos − cosOuter)/(cosInner −
// cosOuter)).
float spotFalloff(const Light& l, vec3 w);

}  // namespace quartet

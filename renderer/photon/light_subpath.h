#pragma once
// Light sub-paths from primary samples (method.md §4): coordinates are fixed per vertex so a
// small mutation of u moves the path locally — emitter [light choice, position 2, direction 2]
// at u[0..4], then bounce b at u[5 + 4b ..]: [lobe, direction 2, Russian roulette].
//
// The photon's throughput β_k at vertex y_k is its flux (Le·cos/pdf at emission, times adjoint
// BSDF weights): a density estimate at a measurement point divides it by the kernel area only.
#include <cstdint>

#include "material/bsdf_world.h"
#include "mcmc/primary_sample.h"
#include "metrics/cost_profile.h"
#include "scene/embree_bvh.h"
#include "scene/light_sampler.h"

namespace quartet {

inline constexpr uint32_t kEmitterCoordinates = 5;
inline constexpr uint32_t kBounceCoordinates = 4;

struct LightVertex {
  const SurfaceHit* hit;  // y_k
  vec3 wi;                // unit, from y_k towards y_{k−1}
  vec3 beta;              // flux arriving at y_k
  int k;                  // y_0 is on the emitter, y_1 the first surface hit
};

struct LightSubpathLength {
  int hits = 0;  // surface vertices y_1..y_k
  int rays = 0;  // closest-hit queries: hits, plus one if the path ended by leaving the scene
};

// Traces X(u) and calls onVertex(const LightVertex&) for every non-delta surface vertex y_k,
// k = 1..maxDepth. No allocation.
template <class OnVertex>
LightSubpathLength traceLightSubpath(const Scene& scene, const EmbreeBvh& bvh, PrimarySample& u,
                                     Rng& rng, int maxDepth, OnVertex&& onVertex) {
  LightLeSample le;
  markCost(CostComponent::PrimarySamples);
  const float uLight = u.get(0, rng);
  const vec2 uPos(u.get(1, rng), u.get(2, rng));
  const vec2 uDir(u.get(3, rng), u.get(4, rng));
  markCost(CostComponent::Emission);
  if (!sampleLightLe(scene, uLight, uPos, uDir, &le) || isBlack(le.beta) || !isFinite(le.beta))
    return {};
  vec3 beta = le.beta;
  // Area lights emit from their surface: offset off it like any surface ray.
  const bool area = glm::dot(le.n, le.n) > 0.f;
  Ray ray{area ? offsetRayOrigin(le.p, le.n, le.dir, le.pErrorMagnitude) : le.p, le.dir};
  LightSubpathLength length;
  const bool absorption = scene.effects.has(Effect::Absorption);
  const Material* medium = nullptr;  // the absorbing dielectric the photon travels inside
  for (int k = 1; k <= maxDepth; ++k) {
    RayHit rh;
    ++length.rays;
    markCost(CostComponent::Trace);
    if (!bvh.intersect(ray, &rh)) break;
    ++length.hits;
    markCost(CostComponent::SurfaceHit);
    const SurfaceHit hit = makeSurfaceHit(scene, ray, rh);
    if (absorption && medium) beta *= glm::exp(-medium->sigmaA() * rh.t);  // Beer–Lambert
    const vec3 wo = -ray.d;  // towards the light: Importance mode's "wo"
    const Material& m = scene.materials[hit.material];
    markCost(CostComponent::Bsdf);
    const BsdfParams bsdf = resolveBsdf(m, scene.textures, hit.uv0, hit.uv1, hit.vertexColor);
    if (!bsdfIsDeltaOnly(bsdf)) {
      markCost(CostComponent::Gather);
      onVertex(LightVertex{&hit, wo, beta, k});
    }
    if (k == maxDepth) break;

    const uint32_t base = kEmitterCoordinates + kBounceCoordinates * static_cast<uint32_t>(k - 1);
    markCost(CostComponent::PrimarySamples);
    const float uLobe = u.get(base, rng);
    const vec2 uBsdf(u.get(base + 1, rng), u.get(base + 2, rng));
    const float uRoulette = u.get(base + 3, rng);
    markCost(CostComponent::Bsdf);
    BsdfWorldSample bs;
    if (!bsdfSampleWorld(bsdf, hit, wo, uLobe, uBsdf, TransportMode::Importance, &bs)) break;
    const vec3 next = beta * bs.weight;
    // Russian roulette on the change of throughput (photons carry flux, so a ratio ≤ 1 is the
    // survival probability that keeps every photon's flux equal to its parent's).
    const float q = glm::min(1.f, maxComponent(next) / glm::max(maxComponent(beta), 1e-30f));
    if (!(q > 0.f) || uRoulette >= q) break;
    beta = next / q;
    if (!isFinite(beta)) break;
    if (absorption && (bs.lobe & kLobeTransmission))
      medium = hit.frontFace && m.absorbs() ? &m : nullptr;
    ray = spawnRay(hit, bs.wi);
  }
  return length;
}

}  // namespace quartet

#pragma once
// The set of light-transport effects a scene calls for (architecture.md "Effects a scene calls
// for"). Computed once at load; transport code specializes on it so an untextured scene pays
// for no texture fetch and a scene without attenuation for no absorption tracking.
#include <cstdint>
#include <string>
#include <vector>

namespace quartet {

enum class Effect : uint32_t {
  Diffuse = 1u << 0,
  Glossy = 1u << 1,            // GGX reflection lobes (plastic coat, conductor)
  DeltaReflection = 1u << 2,   // mirrors, specular reflection of smooth glass
  DeltaRefraction = 1u << 3,   // smooth dielectrics
  RoughRefraction = 1u << 4,   // rough dielectrics
  Absorption = 1u << 5,        // KHR_materials_volume attenuation inside dielectrics
  Textures = 1u << 6,          // any base-colour texture
  EmissiveTextures = 1u << 7,  // any emissive texture on an emitter
  AreaLights = 1u << 8,
  PointLights = 1u << 9,
  SpotLights = 1u << 10,
  DirectionalLights = 1u << 11,
  VertexColors = 1u << 12,      // COLOR_0 on some mesh (makeSurfaceHit interpolates it)
  NormalMaps = 1u << 13,        // a normal texture (makeSurfaceHit perturbs the shading normal)
  EnvironmentLight = 1u << 14,  // an environment map or colour (rays that escape see it)
  AlphaMask = 1u << 15,         // alphaMode MASK cut-outs (an Embree filter on every hit)
};

struct Effects {
  uint32_t mask = 0;
  std::vector<std::string> ignoredExtensions;  // used by the file, not understood, optional

  bool has(Effect e) const { return (mask & static_cast<uint32_t>(e)) != 0; }
  void add(Effect e) { mask |= static_cast<uint32_t>(e); }
  std::vector<std::string> names() const;  // e.g. {"diffuse", "delta-refraction", ...}
  std::string describe() const;            // names joined by ", "
};

const char* effectName(Effect e);

}  // namespace quartet

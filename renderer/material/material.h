#pragma once
// A material as the scene describes it (glTF metallic-roughness + KHR extensions), before any
// texture lookup. `resolveBsdf` (material/bsdf_world.h) turns it into per-hit BSDF parameters.
#include <string>

#include "math/vec.h"

namespace quartet {

// Which BSDF a material maps to. Chosen once at load time so the hot path switches on a byte
// instead of re-deriving the mapping per hit.
enum class MaterialKind : uint8_t {
  Diffuse,           // Lambertian; metallic 0 and KHR_materials_specular {specularFactor: 0}
  Plastic,           // glTF dielectric specular layer (GGX, Fresnel from ior) over Lambertian
  Conductor,         // GGX conductor, F0 = baseColor (metallic 1, alpha >= kDeltaAlpha)
  Mirror,            // perfect specular conductor (metallic 1, alpha < kDeltaAlpha): delta lobe
  MetalMix,          // 0 < metallic < 1: mix(Plastic, Conductor, metallic) as the glTF spec says
  SmoothDielectric,  // KHR_materials_transmission, alpha < kDeltaAlpha: delta reflect + refract
  RoughDielectric,   // KHR_materials_transmission with roughness: GGX reflect + refract (Walter 07)
};

// GGX alpha (= perceptual roughness²) below which a lobe is treated as a delta distribution.
inline constexpr float kDeltaAlpha = 1e-3f;

// A material's reference to a texture: which Scene texture, which TEXCOORD set, and the
// KHR_texture_transform map uv' = T·R·S·uv (offset, rotation, scale as the extension defines
// them; the identity without it), folded at load into a 2 × 2 matrix and an offset.
struct TextureSlot {
  int texture = -1;  // index into Scene::textures, −1 none
  int texCoord = 0;
  vec2 row0{1.f, 0.f}, row1{0.f, 1.f};
  vec2 offset{0.f};
  bool transformed = false;

  bool present() const { return texture >= 0; }
  vec2 uv(vec2 uv0, vec2 uv1) const {
    const vec2 t = texCoord == 1 ? uv1 : uv0;
    if (!transformed) return t;
    return vec2(glm::dot(row0, t), glm::dot(row1, t)) + offset;
  }
};

struct Material {
  std::string name;
  MaterialKind kind = MaterialKind::Diffuse;
  vec3 baseColor{0.8f};
  float metallic = 0.f;
  float roughness = 1.f;  // perceptual; alpha = roughness²
  float ior = 1.5f;
  float specularFactor = 1.f;  // KHR_materials_specular
  vec3 specularColor{1.f};     // KHR_materials_specular
  float transmission = 0.f;    // KHR_materials_transmission
  float thickness = 0.f;       // KHR_materials_volume
  vec3 attenuationColor{1.f};  // KHR_materials_volume
  float attenuationDistance = kInfinity;
  vec3 emission{0.f};                    // emissiveFactor × KHR_materials_emissive_strength
  TextureSlot baseColorTexture;          // sRGB; multiplies baseColor
  TextureSlot metallicRoughnessTexture;  // linear; B × metallic, G × roughness
  TextureSlot emissiveTexture;           // sRGB; multiplies emission
  TextureSlot normalTexture;             // linear; tangent-space normals (scene/normal_map.h)
  float normalScale = 1.f;               // scales the map's x and y
  bool doubleSided = false;
  // alphaMode MASK: the surface is absent where baseColorFactor.a × the texture's alpha falls
  // below alphaCutoff (the ray passes through, embree_bvh.cpp's filter). BLEND is opaque.
  bool alphaMask = false;
  float alphaCutoff = 0.5f;
  float baseAlpha = 1.f;  // baseColorFactor's alpha

  float alpha() const { return roughness * roughness; }
  bool emissive() const { return emission.x > 0.f || emission.y > 0.f || emission.z > 0.f; }
  // Beer–Lambert absorption coefficient σ_a = −ln(attenuationColor)/attenuationDistance.
  bool absorbs() const { return std::isfinite(attenuationDistance) && attenuationDistance > 0.f; }
  vec3 sigmaA() const {
    if (!absorbs()) return vec3(0.f);
    return -glm::log(glm::max(attenuationColor, vec3(1e-6f))) / attenuationDistance;
  }
};

}  // namespace quartet

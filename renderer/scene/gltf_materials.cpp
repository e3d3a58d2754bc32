#include "scene/gltf_materials.h"

#include <array>

#include "scene/gltf_textures.h"

namespace quartet::gltf {
namespace {

// Numbers arrive as int or real Values: an integer 0 is not IsReal() (deps.md pitfall 7).
double numberOr(const Context& ctx, const tinygltf::Value& obj, const char* key, double fallback,
                const std::string& what) {
  if (!obj.IsObject() || !obj.Has(key)) return fallback;
  const tinygltf::Value& v = obj.Get(key);
  if (!v.IsNumber()) ctx.fail(what + ": " + key + " is not a number");
  return v.GetNumberAsDouble();
}

vec3 colorOr(const Context& ctx, const tinygltf::Value& obj, const char* key, vec3 fallback,
             const std::string& what) {
  if (!obj.IsObject() || !obj.Has(key)) return fallback;
  const tinygltf::Value& v = obj.Get(key);
  if (!v.IsArray() || v.ArrayLen() != 3) ctx.fail(what + ": " + key + " is not an RGB array");
  vec3 c;
  for (int i = 0; i < 3; ++i) {
    if (!v.Get(i).IsNumber()) ctx.fail(what + ": " + key + " is not an RGB array");
    c[i] = static_cast<float>(v.Get(i).GetNumberAsDouble());
  }
  return c;
}

const tinygltf::Value& extension(const tinygltf::Material& m, const char* name) {
  static const tinygltf::Value kNone;
  auto it = m.extensions.find(name);
  return it == m.extensions.end() ? kNone : it->second;
}

void warnIgnoredTextures(Context& ctx, const tinygltf::Value& ext, const char* extName,
                         std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (ext.IsObject() && ext.Has(key))
      ctx.warnOnce(std::string(extName) + "." + key + " is ignored (factor used alone)");
}

void requireFinite(const Context& ctx, float v, const std::string& what, const char* key) {
  if (!std::isfinite(v)) ctx.fail(what + ": " + key + " is not finite");
}

MaterialKind chooseKind(Context& ctx, const Material& m, const std::string& what) {
  if (m.transmission > 0.f) {
    if (m.transmission < 1.f)
      ctx.warn(what + ": transmissionFactor " + std::to_string(m.transmission) +
               " is treated as fully transmissive (Quartet has no partial transmission)");
    return m.alpha() < kDeltaAlpha ? MaterialKind::SmoothDielectric : MaterialKind::RoughDielectric;
  }
  // A metalness texture makes metallic vary over the surface: MetalMix covers every value.
  if (m.metallicRoughnessTexture.present() && m.metallic > 0.f) return MaterialKind::MetalMix;
  if (m.metallic >= 1.f)
    return m.alpha() < kDeltaAlpha ? MaterialKind::Mirror : MaterialKind::Conductor;
  if (m.metallic > 0.f) return MaterialKind::MetalMix;
  return m.specularFactor == 0.f ? MaterialKind::Diffuse : MaterialKind::Plastic;
}

Material convertMaterial(Context& ctx, const tinygltf::Material& gm, int index) {
  const std::string what = describeObject("material", index, gm.name);
  Material m;
  m.name = gm.name.empty() ? "material " + std::to_string(index) : gm.name;
  const auto& pbr = gm.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() < 3) ctx.fail(what + ": baseColorFactor needs 4 numbers");
  m.baseColor = glm::clamp(
      vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]), 0.f, 1.f);
  m.metallic = glm::clamp(static_cast<float>(pbr.metallicFactor), 0.f, 1.f);
  m.roughness = glm::clamp(static_cast<float>(pbr.roughnessFactor), 0.f, 1.f);
  vec3 emissive(0.f);
  if (gm.emissiveFactor.size() >= 3)
    emissive = vec3(gm.emissiveFactor[0], gm.emissiveFactor[1], gm.emissiveFactor[2]);
  m.doubleSided = gm.doubleSided;

  const auto& ior = extension(gm, "KHR_materials_ior");
  m.ior = static_cast<float>(numberOr(ctx, ior, "ior", 1.5, what));
  if (!(m.ior >= 1.f)) {
    ctx.warn(what + ": ior " + std::to_string(m.ior) + " < 1 replaced by 1.5");
    m.ior = 1.5f;
  }
  const auto& specular = extension(gm, "KHR_materials_specular");
  m.specularFactor = glm::clamp(
      static_cast<float>(numberOr(ctx, specular, "specularFactor", 1.0, what)), 0.f, 1.f);
  m.specularColor =
      glm::max(colorOr(ctx, specular, "specularColorFactor", vec3(1.f), what), vec3(0.f));
  warnIgnoredTextures(ctx, specular, "KHR_materials_specular",
                      {"specularTexture", "specularColorTexture"});
  const auto& transmission = extension(gm, "KHR_materials_transmission");
  m.transmission = glm::clamp(
      static_cast<float>(numberOr(ctx, transmission, "transmissionFactor", 0.0, what)), 0.f, 1.f);
  warnIgnoredTextures(ctx, transmission, "KHR_materials_transmission", {"transmissionTexture"});
  const auto& volume = extension(gm, "KHR_materials_volume");
  m.thickness =
      glm::max(static_cast<float>(numberOr(ctx, volume, "thicknessFactor", 0.0, what)), 0.f);
  m.attenuationDistance = static_cast<float>(
      numberOr(ctx, volume, "attenuationDistance", std::numeric_limits<double>::infinity(), what));
  if (!(m.attenuationDistance > 0.f)) {
    ctx.warn(what + ": attenuationDistance must be positive; no absorption used");
    m.attenuationDistance = kInfinity;
  }
  m.attenuationColor =
      glm::clamp(colorOr(ctx, volume, "attenuationColor", vec3(1.f), what), 0.f, 1.f);
  warnIgnoredTextures(ctx, volume, "KHR_materials_volume", {"thicknessTexture"});
  const auto& strength = extension(gm, "KHR_materials_emissive_strength");
  m.emission = glm::max(
      emissive * static_cast<float>(numberOr(ctx, strength, "emissiveStrength", 1.0, what)),
      vec3(0.f));

  for (float v : {m.baseColor.x, m.baseColor.y, m.baseColor.z, m.metallic, m.roughness})
    requireFinite(ctx, v, what, "pbrMetallicRoughness factor");
  requireFinite(ctx, m.ior, what, "ior");
  if (!isFinite(m.emission)) ctx.fail(what + ": emission is not finite");
  if (!isFinite(m.specularColor) || !std::isfinite(m.specularFactor) ||
      !std::isfinite(m.thickness) || !isFinite(m.attenuationColor))
    ctx.fail(what + ": an extension parameter is not finite");

  m.baseColorTexture = textureSlotFor(ctx, pbr.baseColorTexture, what + " baseColorTexture", true);
  m.emissiveTexture = textureSlotFor(ctx, gm.emissiveTexture, what + " emissiveTexture", true);
  m.metallicRoughnessTexture =
      textureSlotFor(ctx, pbr.metallicRoughnessTexture, what + " metallicRoughnessTexture", false);
  {
    tinygltf::TextureInfo normal;
    normal.index = gm.normalTexture.index;
    normal.texCoord = gm.normalTexture.texCoord;
    normal.extensions = gm.normalTexture.extensions;
    m.normalTexture = textureSlotFor(ctx, normal, what + " normalTexture", false);
    m.normalScale = static_cast<float>(gm.normalTexture.scale);
    requireFinite(ctx, m.normalScale, what, "normalTexture.scale");
  }
  if (gm.occlusionTexture.index >= 0) ctx.warnOnce("occlusionTexture is ignored");
  if (gm.alphaMode == "MASK") {
    m.alphaMask = true;
    m.alphaCutoff = static_cast<float>(gm.alphaCutoff);
    requireFinite(ctx, m.alphaCutoff, what, "alphaCutoff");
    if (pbr.baseColorFactor.size() == 4) m.baseAlpha = static_cast<float>(pbr.baseColorFactor[3]);
    if (m.emissive())
      ctx.warnOnce(
          "alphaMode MASK on an emitter: rays pass its holes, but its light is sampled over the "
          "whole triangle");
  } else if (gm.alphaMode != "OPAQUE") {
    ctx.warnOnce("alphaMode " + gm.alphaMode + " is not supported; such surfaces are opaque");
  }

  m.kind = chooseKind(ctx, m, what);
  return m;
}

}  // namespace

void convertMaterials(Context& ctx) {
  const auto& materials = ctx.model.materials;
  // A measurement point stores its material in 16 bits (camera/measurement_points.h), one index
  // kept for the default material.
  if (materials.size() > kMaxMaterials - 1)
    ctx.fail(std::to_string(materials.size()) + " materials; at most " +
             std::to_string(kMaxMaterials - 1) + " are supported");
  ctx.scene.materials.reserve(materials.size() + 1);
  for (size_t i = 0; i < materials.size(); ++i)
    ctx.scene.materials.push_back(convertMaterial(ctx, materials[i], static_cast<int>(i)));
}

uint32_t sceneMaterialFor(Context& ctx, int gltfMaterial, const std::string& what) {
  if (gltfMaterial >= 0) {
    if (static_cast<size_t>(gltfMaterial) >= ctx.model.materials.size())
      ctx.fail(what + " refers to material " + std::to_string(gltfMaterial) +
               ", which does not exist");
    return static_cast<uint32_t>(gltfMaterial);
  }
  if (ctx.defaultMaterial < 0) {
    // glTF 2.0 §3.9.6 "Default Material": the material properties' defaults, i.e. white,
    // metallic 1, roughness 1 — a rough white conductor, not a plastic.
    Material m;
    m.name = "default";
    m.baseColor = vec3(1.f);
    m.metallic = 1.f;
    m.roughness = 1.f;
    m.kind = MaterialKind::Conductor;
    ctx.defaultMaterial = static_cast<int>(ctx.scene.materials.size());
    ctx.scene.materials.push_back(m);
    ctx.warn(
        "primitives without a material use the glTF default material (white, metallic 1, "
        "roughness 1)");
  }
  return static_cast<uint32_t>(ctx.defaultMaterial);
}

}  // namespace quartet::gltf

#pragma once
// glTF materials (metallic-roughness + KHR_materials_{ior,specular,transmission,volume,
// emissive_strength}) → Material with its MaterialKind, and their textures → Texture.
#include <cstdint>
#include <string>

#include "scene/gltf_context.h"

namespace quartet::gltf {

// Fills Scene::materials so that index i is glTF material i (textures decoded on the way).
void convertMaterials(Context& ctx);

// Scene material index for a primitive's `material` (−1 → the glTF default material, appended
// to Scene::materials on first use).
uint32_t sceneMaterialFor(Context& ctx, int gltfMaterial, const std::string& what);

}  // namespace quartet::gltf

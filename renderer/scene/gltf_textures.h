#pragma once
// glTF textures → linear-RGB Texture, from the images tinygltf has already decoded (stb_image,
// 8- or 16-bit, expanded to RGBA). One Scene texture per glTF image and encoding: base-colour
// and emissive textures are sRGB-encoded, metallic-roughness ones linear data.
#include <string>

#include "material/material.h"
#include "scene/gltf_context.h"

namespace quartet::gltf {

// Scene::textures index for a material's texture reference, −1 when it has none.
int sceneTextureFor(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what,
                    bool srgb);

// The whole reference: texture, TEXCOORD set and its KHR_texture_transform.
TextureSlot textureSlotFor(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what,
                           bool srgb);

// The TEXCOORD set a texture reads (0 or 1; higher sets fall back to 0 with a warning).
int texCoordSet(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what);

}  // namespace quartet::gltf

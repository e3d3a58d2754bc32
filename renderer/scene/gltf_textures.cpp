#include "scene/gltf_textures.h"

#include <array>
#include <cstring>

namespace quartet::gltf {
namespace {

// sRGB EOTF (IEC 61966-2-1) per 8-bit code, computed once.
const std::array<float, 256>& srgb8ToLinear() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = srgbToLinear(i / 255.f);
    return t;
  }();
  return table;
}

Texture decodeImage(const Context& ctx, const tinygltf::Image& image, int index) {
  const std::string what =
      describeObject("image", index, image.name.empty() ? image.uri : image.name);
  if (image.image.empty() || image.width <= 0 || image.height <= 0)
    ctx.fail(what + " could not be loaded or decoded");
  const int channels = image.component;
  const int bytesPerChannel = image.bits == 16 ? 2 : image.bits == 8 ? 1 : 0;
  if (channels < 1 || channels > 4 || bytesPerChannel == 0)
    ctx.fail(what + " has an unsupported pixel format (" + std::to_string(channels) +
             " channels, " + std::to_string(image.bits) + " bits)");
  const size_t pixels = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  if (image.image.size() < pixels * channels * bytesPerChannel)
    ctx.fail(what + ": decoded data is shorter than its size says");

  Texture tex;
  tex.width = image.width;
  tex.height = image.height;
  tex.texels.resize(pixels);
  const auto& lut = srgb8ToLinear();
  const uint8_t* src = image.image.data();
  auto channel = [&](size_t pixel, int c) -> float {
    const size_t at = (pixel * channels + c) * bytesPerChannel;
    if (bytesPerChannel == 1) return lut[src[at]];
    uint16_t v;
    std::memcpy(&v, src + at, 2);  // stb_image returns 16-bit samples in native byte order
    return srgbToLinear(v / 65535.f);
  };
  glm::dvec3 sum(0.0);
  for (size_t p = 0; p < pixels; ++p) {
    // Grey (+alpha) images replicate their one colour channel; alpha is never used.
    vec3 rgb =
        channels >= 3 ? vec3(channel(p, 0), channel(p, 1), channel(p, 2)) : vec3(channel(p, 0));
    tex.texels[p] = rgb;
    sum += glm::dvec3(rgb);
  }
  tex.average = vec3(sum / static_cast<double>(pixels));
  return tex;
}

}  // namespace

int sceneTextureFor(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what) {
  if (info.index < 0) return -1;
  const auto& model = ctx.model;
  if (static_cast<size_t>(info.index) >= model.textures.size())
    ctx.fail(what + " refers to texture " + std::to_string(info.index) + ", which does not exist");
  if (info.extensions.count("KHR_texture_transform"))
    ctx.recordIgnoredExtension("KHR_texture_transform");
  const tinygltf::Texture& texture = model.textures[info.index];
  if (texture.source < 0 || static_cast<size_t>(texture.source) >= model.images.size())
    ctx.fail(describeObject("texture", info.index, texture.name) + " has no usable image source");
  if (texture.sampler >= 0 && static_cast<size_t>(texture.sampler) < model.samplers.size()) {
    const auto& sampler = model.samplers[texture.sampler];
    if (sampler.wrapS != TINYGLTF_TEXTURE_WRAP_REPEAT ||
        sampler.wrapT != TINYGLTF_TEXTURE_WRAP_REPEAT)
      ctx.warnOnce("texture wrap modes other than REPEAT are treated as REPEAT");
  }
  auto cached = ctx.textureOfImage.find(texture.source);
  if (cached != ctx.textureOfImage.end()) return cached->second;
  const int sceneIndex = static_cast<int>(ctx.scene.textures.size());
  ctx.scene.textures.push_back(decodeImage(ctx, model.images[texture.source], texture.source));
  ctx.textureOfImage.emplace(texture.source, sceneIndex);
  return sceneIndex;
}

int texCoordSet(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what) {
  if (info.index < 0) return 0;
  if (info.texCoord == 0 || info.texCoord == 1) return info.texCoord;
  ctx.warn(what + ": TEXCOORD_" + std::to_string(info.texCoord) +
           " is not supported; TEXCOORD_0 used instead");
  return 0;
}

}  // namespace quartet::gltf

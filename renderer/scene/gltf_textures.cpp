#include "scene/gltf_textures.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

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

Texture decodeImage(const Context& ctx, const tinygltf::Image& image, int index, bool srgb) {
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
    if (bytesPerChannel == 1) return srgb ? lut[src[at]] : src[at] / 255.f;
    uint16_t v;
    std::memcpy(&v, src + at, 2);  // stb_image returns 16-bit samples in native byte order
    return srgb ? srgbToLinear(v / 65535.f) : v / 65535.f;
  };
  glm::dvec3 sum(0.0);
  for (size_t p = 0; p < pixels; ++p) {
    // Grey (+alpha) images replicate their one colour channel.
    vec3 rgb =
        channels >= 3 ? vec3(channel(p, 0), channel(p, 1), channel(p, 2)) : vec3(channel(p, 0));
    tex.texels[p] = rgb;
    sum += glm::dvec3(rgb);
  }
  tex.average = vec3(sum / static_cast<double>(pixels));
  // Alpha is linear whatever the colour encoding (glTF: "the alpha channel is linear").
  if (channels == 2 || channels == 4) {
    std::vector<float> alpha(pixels);
    bool opaque = true;
    for (size_t p = 0; p < pixels; ++p) {
      const size_t at = (p * channels + channels - 1) * bytesPerChannel;
      uint16_t v = src[at];
      if (bytesPerChannel == 2) std::memcpy(&v, src + at, 2);
      alpha[p] = bytesPerChannel == 1 ? v / 255.f : v / 65535.f;
      opaque = opaque && alpha[p] >= 1.f;
    }
    if (!opaque) tex.alpha = std::move(alpha);
  }
  return tex;
}

}  // namespace

int sceneTextureFor(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what,
                    bool srgb) {
  if (info.index < 0) return -1;
  const auto& model = ctx.model;
  if (static_cast<size_t>(info.index) >= model.textures.size())
    ctx.fail(what + " refers to texture " + std::to_string(info.index) + ", which does not exist");
  const tinygltf::Texture& texture = model.textures[info.index];
  if (texture.source < 0 || static_cast<size_t>(texture.source) >= model.images.size())
    ctx.fail(describeObject("texture", info.index, texture.name) + " has no usable image source");
  if (texture.sampler >= 0 && static_cast<size_t>(texture.sampler) < model.samplers.size()) {
    const auto& sampler = model.samplers[texture.sampler];
    if (sampler.wrapS != TINYGLTF_TEXTURE_WRAP_REPEAT ||
        sampler.wrapT != TINYGLTF_TEXTURE_WRAP_REPEAT)
      ctx.warnOnce("texture wrap modes other than REPEAT are treated as REPEAT");
  }
  // One Scene texture per image and encoding (an image could serve as colour and as data).
  const int key = 2 * texture.source + (srgb ? 1 : 0);
  auto cached = ctx.textureOfImage.find(key);
  if (cached != ctx.textureOfImage.end()) return cached->second;
  const int sceneIndex = static_cast<int>(ctx.scene.textures.size());
  ctx.scene.textures.push_back(
      decodeImage(ctx, model.images[texture.source], texture.source, srgb));
  ctx.textureOfImage.emplace(key, sceneIndex);
  return sceneIndex;
}

namespace {

double numberAt(const tinygltf::Value& v, int i) {
  return v.IsArray() && v.ArrayLen() > static_cast<size_t>(i) && v.Get(i).IsNumber()
             ? v.Get(i).GetNumberAsDouble()
             : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TextureSlot textureSlotFor(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what,
                           bool srgb) {
  TextureSlot slot;
  slot.texture = sceneTextureFor(ctx, info, what, srgb);
  if (slot.texture < 0) return slot;
  slot.texCoord = texCoordSet(ctx, info, what);
  auto it = info.extensions.find("KHR_texture_transform");
  if (it == info.extensions.end() || !it->second.IsObject()) return slot;
  const tinygltf::Value& t = it->second;
  // uv' = T·R·S·uv with R = [cos r, sin r; −sin r, cos r] (the extension's definition).
  glm::dvec2 offset(0.0), scale(1.0);
  double rotation = 0.0;
  if (t.Has("offset")) offset = {numberAt(t.Get("offset"), 0), numberAt(t.Get("offset"), 1)};
  if (t.Has("scale")) scale = {numberAt(t.Get("scale"), 0), numberAt(t.Get("scale"), 1)};
  if (t.Has("rotation") && t.Get("rotation").IsNumber())
    rotation = t.Get("rotation").GetNumberAsDouble();
  if (!std::isfinite(offset.x) || !std::isfinite(offset.y) || !std::isfinite(scale.x) ||
      !std::isfinite(scale.y) || !std::isfinite(rotation))
    ctx.fail(what + ": KHR_texture_transform offset, rotation and scale must be finite numbers");
  if (t.Has("texCoord") && t.Get("texCoord").IsInt()) {
    const int set = t.Get("texCoord").GetNumberAsInt();
    if (set == 0 || set == 1)
      slot.texCoord = set;
    else
      ctx.warn(what + ": KHR_texture_transform texCoord " + std::to_string(set) +
               " is not supported; TEXCOORD_" + std::to_string(slot.texCoord) + " used instead");
  }
  const double c = std::cos(rotation), s = std::sin(rotation);
  slot.row0 = vec2(c * scale.x, s * scale.y);
  slot.row1 = vec2(-s * scale.x, c * scale.y);
  slot.offset = vec2(offset);
  slot.transformed = true;
  return slot;
}

int texCoordSet(Context& ctx, const tinygltf::TextureInfo& info, const std::string& what) {
  if (info.index < 0) return 0;
  if (info.texCoord == 0 || info.texCoord == 1) return info.texCoord;
  ctx.warn(what + ": TEXCOORD_" + std::to_string(info.texCoord) +
           " is not supported; TEXCOORD_0 used instead");
  return 0;
}

}  // namespace quartet::gltf

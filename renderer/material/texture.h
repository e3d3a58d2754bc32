#pragma once
// An RGB texture in linear colour (sRGB-encoded images are decoded at load time), sampled
// bilinearly with repeat wrapping as glTF's default sampler asks.
#include <vector>

#include "math/vec.h"

namespace quartet {

struct Texture {
  int width = 0;
  int height = 0;
  std::vector<vec3> texels;  // row-major, row 0 at v = 0 (glTF: top of the image)
  vec3 average{0.f};
  // The image's alpha channel, kept only when some texel is not opaque (alphaMode MASK reads it).
  std::vector<float> alpha;

  vec3 texel(int x, int y) const {
    x %= width;
    y %= height;
    if (x < 0) x += width;
    if (y < 0) y += height;
    return texels[static_cast<size_t>(y) * width + x];
  }
  vec3 lookup(vec2 uv) const {
    if (width == 0 || !std::isfinite(uv.x) || !std::isfinite(uv.y)) return average;
    float fx = uv.x * width - 0.5f, fy = uv.y * height - 0.5f;
    float x0 = std::floor(fx), y0 = std::floor(fy);
    float tx = fx - x0, ty = fy - y0;
    // Keep coordinates in int range for very large uv (repeat makes the integer part moot).
    int ix = static_cast<int>(std::fmod(x0, static_cast<float>(width)));
    int iy = static_cast<int>(std::fmod(y0, static_cast<float>(height)));
    return glm::mix(glm::mix(texel(ix, iy), texel(ix + 1, iy), tx),
                    glm::mix(texel(ix, iy + 1), texel(ix + 1, iy + 1), tx), ty);
  }
  // Alpha at uv, bilinear with repeat wrapping like lookup(); 1 without an alpha channel.
  float alphaLookup(vec2 uv) const {
    if (alpha.empty() || !std::isfinite(uv.x) || !std::isfinite(uv.y)) return 1.f;
    const float fx = uv.x * width - 0.5f, fy = uv.y * height - 0.5f;
    const float x0 = std::floor(fx), y0 = std::floor(fy);
    const float tx = fx - x0, ty = fy - y0;
    const int ix = static_cast<int>(std::fmod(x0, static_cast<float>(width)));
    const int iy = static_cast<int>(std::fmod(y0, static_cast<float>(height)));
    auto at = [&](int x, int y) {
      x %= width;
      y %= height;
      if (x < 0) x += width;
      if (y < 0) y += height;
      return alpha[static_cast<size_t>(y) * width + x];
    };
    const float top = at(ix, iy) + tx * (at(ix + 1, iy) - at(ix, iy));
    const float bottom = at(ix, iy + 1) + tx * (at(ix + 1, iy + 1) - at(ix, iy + 1));
    return top + ty * (bottom - top);
  }
};

inline float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace quartet

#pragma once
// A linear-RGB float image as the renderer produces it and the writers consume it.
#include <cstddef>
#include <vector>

#include "math/vec.h"

namespace quartet {

// Row-major, row 0 at the top, three floats per pixel in linear (scene-referred) RGB.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;

  static Image filled(int width, int height, vec3 value = vec3(0.f)) {
    Image image{width, height, {}};
    image.rgb.reserve(image.pixelCount() * 3);
    for (std::size_t i = 0; i < image.pixelCount(); ++i) {
      image.rgb.insert(image.rgb.end(), {value.r, value.g, value.b});
    }
    return image;
  }

  std::size_t pixelCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  // Index of the red float of pixel (x, y) in rgb.
  std::size_t offset(int x, int y) const {
    return 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x));
  }
  vec3 at(int x, int y) const {
    const float* p = &rgb[offset(x, y)];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, vec3 value) {
    float* p = &rgb[offset(x, y)];
    p[0] = value.r;
    p[1] = value.g;
    p[2] = value.b;
  }
};

}  // namespace quartet

#pragma once
// Perspective pinhole camera in world space. glTF cameras look down their local −z with +y up.
#include <string>

#include "math/vec.h"

namespace quartet {

struct Camera {
  std::string name;
  vec3 position{0.f};
  vec3 right{1.f, 0.f, 0.f};
  vec3 up{0.f, 1.f, 0.f};
  vec3 forward{0.f, 0.f, -1.f};
  float yfov = 0.8f;        // radians, vertical
  float aspectRatio = 0.f;  // from glTF if given; the image size decides when rendering
  float znear = 0.f;

  // Primary ray through film position (sx, sy) ∈ [0,1)², (0,0) the top-left corner of the image.
  Ray generateRay(vec2 s, float imageAspect) const {
    float tanHalf = std::tan(0.5f * yfov);
    float x = (2.f * s.x - 1.f) * tanHalf * imageAspect;
    float y = (1.f - 2.f * s.y) * tanHalf;
    Ray r;
    r.o = position;
    r.d = glm::normalize(forward + x * right + y * up);
    r.tmin = 0.f;
    return r;
  }
};

// A camera outside the scene's bounds looking at their centre along −z, for scenes with none.
inline Camera frameBounds(const Bounds3& b, float yfov = 0.8f) {
  Camera c;
  c.name = "default";
  c.yfov = yfov;
  vec3 d = b.empty() ? vec3(1.f) : b.diagonal();
  float radius = 0.5f * glm::length(d);
  c.position = b.center() + vec3(0.f, 0.f, radius / std::tan(0.5f * yfov) + 0.5f * d.z);
  return c;
}

}  // namespace quartet

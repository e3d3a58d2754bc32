// Robust ray origins (math/ray_offset.h): the offset origin lies off the surface on the side the
// ray leaves through, at every scene scale, and near the coordinate origin the offset scales with
// the point's error magnitude.
#include <gtest/gtest.h>

#include <cmath>

#include "math/ray_offset.h"

namespace quartet {
namespace {

// Signed distance of o from the plane through p with unit normal n, in double.
double signedDistance(vec3 o, vec3 p, vec3 n) {
  return glm::dot(dvec3(o) - dvec3(p), dvec3(n));
}

TEST(RayOffset, OriginLeavesTheSurfaceToTheSideOfTheRayAtEveryScale) {
  const vec3 ng = glm::normalize(vec3(1.f, -2.f, 3.f));
  const vec3 tangent = glm::normalize(glm::cross(ng, vec3(0.f, 0.f, 1.f)));
  for (float scale : {1e-3f, 1.f, 1e3f, 1e5f}) {
    for (vec3 p : {vec3(0.3f, 0.7f, -0.2f) * scale, vec3(2e-5f, 0.f, -1e-5f) * scale}) {
      const float magnitude = std::max(maxComponent(glm::abs(p)), 1e-30f);
      // Leaving above the surface, below it, and at a grazing angle to either side.
      for (vec3 dir :
           {ng, -ng, glm::normalize(tangent + 0.01f * ng), glm::normalize(tangent - 0.01f * ng)}) {
        const vec3 o = offsetRayOrigin(p, ng, dir, magnitude);
        const double d = signedDistance(o, p, ng);
        const double side = glm::dot(dir, ng) > 0.f ? 1.0 : -1.0;
        EXPECT_GT(side * d, 0.0) << "scale " << scale << " p " << p.x << " dir·n " << side;
        // Off the surface, but by little: far less than the scene's own size.
        EXPECT_LT(glm::length(dvec3(o) - dvec3(p)), 1e-3 * magnitude) << "scale " << scale;
      }
    }
  }
}

TEST(RayOffset, NearTheOriginTheOffsetFollowsTheErrorMagnitude) {
  const vec3 p(0.f), ng(0.f, 0.f, 1.f);
  const vec3 small = offsetRayOrigin(p, ng, ng, 1e-3f), unit = offsetRayOrigin(p, ng, ng, 1.f);
  EXPECT_GT(small.z, 0.f);
  EXPECT_NEAR(small.z / unit.z, 1e-3f, 1e-6f);
  // A vertex at the origin still gets a magnitude, so it still moves.
  EXPECT_GT(errorMagnitude(1.f, 0.f, 0.f, vec3(0.f), vec3(1.f), vec3(2.f)), 0.f);
  EXPECT_FLOAT_EQ(
      errorMagnitude(0.5f, 0.5f, 0.f, vec3(2.f, 0.f, 0.f), vec3(0.f, -4.f, 0.f), vec3(9.f)), 2.f);
}

}  // namespace
}  // namespace quartet

// A triangle's curvature (camera/surface_curvature.h), which widens the disc kernel on curved
// surfaces.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/surface_curvature.h"

namespace quartet {
namespace {

// A UV sphere's vertex normals are the sphere's, so the chord ratio gives κ = 1/R; a box's flat
// faces give 0.
TEST(SurfaceCurvature, IsTheInverseRadiusOnASphereAndZeroOnPlanes) {
  Scene s;
  const float R = 0.25f;
  const vec3 n0 = glm::normalize(vec3(1.f, 0.f, 0.f)), n1 = glm::normalize(vec3(1.f, 0.2f, 0.f)),
             n2 = glm::normalize(vec3(1.f, 0.f, 0.2f));
  s.positions = {R * n0, R * n1, R * n2, vec3(0.f), vec3(1.f, 0.f, 0.f), vec3(0.f, 1.f, 0.f)};
  s.normals = {n0, n1, n2, vec3(0.f, 0.f, 1.f), vec3(0.f, 0.f, 1.f), vec3(0.f, 0.f, 1.f)};
  s.triangles = {uvec3(0, 1, 2), uvec3(3, 4, 5)};
  const SurfaceCurvature sphere = triangleCurvature(s, kNoInstance, 0),
                         plane = triangleCurvature(s, kNoInstance, 1);
  EXPECT_NEAR(sphere.curvature, 1.f / R, 1e-3f / R);
  EXPECT_NEAR(sphere.edge, glm::length(R * n1 - R * n2), 1e-6f);
  EXPECT_EQ(plane.curvature, 0.f);
  EXPECT_NEAR(plane.edge, std::sqrt(2.f), 1e-6f);
}

}  // namespace
}  // namespace quartet

// Embree queries and robust ray offsets: exact hits, occlusion segments, no self-intersection
// at any scene scale, no leaks through the edges and corners of a closed box.
#include <gtest/gtest.h>

#include "sampling/rng.h"
#include "sampling/warp.h"
#include "scene/embree_bvh.h"

namespace quartet {
namespace {

void addQuad(Scene& s, vec3 a, vec3 b, vec3 c, vec3 d) {
  const uint32_t base = static_cast<uint32_t>(s.positions.size());
  vec3 n = glm::normalize(glm::cross(b - a, c - a));
  for (vec3 p : {a, b, c, d}) {
    s.positions.push_back(p);
    s.normals.push_back(n);
    s.uv0.push_back(vec2(0));
    s.uv1.push_back(vec2(0));
  }
  s.triangles.push_back(uvec3(base, base + 1, base + 2));
  s.triangles.push_back(uvec3(base, base + 2, base + 3));
  s.triMaterial.insert(s.triMaterial.end(), {0, 0});
  s.triLight.insert(s.triLight.end(), {-1, -1});
}

Scene finish(Scene s) {
  s.materials.resize(1);
  for (vec3 p : s.positions) s.bounds.extend(p);
  return s;
}

// A closed cube [−h, h]³ whose faces face inward.
Scene closedCube(float h) {
  Scene s;
  const vec3 v[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                     {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
  addQuad(s, v[0], v[1], v[2], v[3]);  // z = −h, normal +z (inward)
  addQuad(s, v[4], v[7], v[6], v[5]);  // z = +h
  addQuad(s, v[0], v[3], v[7], v[4]);  // x = −h
  addQuad(s, v[1], v[5], v[6], v[2]);  // x = +h
  addQuad(s, v[0], v[4], v[5], v[1]);  // y = −h
  addQuad(s, v[3], v[2], v[6], v[7]);  // y = +h
  return finish(s);
}

TEST(EmbreeBvh, IntersectReportsDistanceTriangleAndFace) {
  Scene s = closedCube(1.f);
  EmbreeBvh bvh(s);
  Ray r{vec3(0.25f, -0.5f, 0.f), vec3(0, 0, -1)};
  RayHit h;
  ASSERT_TRUE(bvh.intersect(r, &h));
  EXPECT_NEAR(h.t, 1.f, 1e-6f);
  EXPECT_LT(h.triangle, 2u);  // the z = −h face
  SurfaceHit sh = makeSurfaceHit(s, r, h);
  EXPECT_NEAR(sh.p.x, 0.25f, 1e-6f);
  EXPECT_NEAR(sh.p.y, -0.5f, 1e-6f);
  EXPECT_NEAR(sh.p.z, -1.f, 1e-6f);
  EXPECT_NEAR(sh.ng.z, 1.f, 1e-6f);
  EXPECT_TRUE(sh.frontFace);
  EXPECT_NEAR(sh.shading.n.z, 1.f, 1e-6f);
  r.tmax = 0.99f;
  EXPECT_FALSE(bvh.intersect(r, &h));
}

TEST(EmbreeBvh, OccludedHonoursTheSegment) {
  Scene s = closedCube(1.f);
  EmbreeBvh bvh(s);
  EXPECT_FALSE(bvh.occluded(Ray{vec3(0.f), vec3(1, 0, 0), 0.f, 0.9f}));
  EXPECT_TRUE(bvh.occluded(Ray{vec3(0.f), vec3(1, 0, 0), 0.f, 1.1f}));
}

TEST(EmbreeBvh, InvalidRaysAreRejectedNotTraced) {
  Scene s = closedCube(1.f);
  EmbreeBvh bvh(s);
  RayHit h;
  const float nan = std::nanf("");
  EXPECT_FALSE(bvh.intersect(Ray{vec3(0.f), vec3(nan, 0, 0)}, &h));
  EXPECT_FALSE(bvh.intersect(Ray{vec3(kInfinity, 0, 0), vec3(1, 0, 0)}, &h));
  EXPECT_FALSE(bvh.intersect(Ray{vec3(0.f), vec3(0.f)}, &h));
  EXPECT_TRUE(bvh.occluded(Ray{vec3(0.f), vec3(nan, 0, 0)}));
}

class ScaleTest : public ::testing::TestWithParam<float> {};

// Rays spawned from a surface, to either side, never hit that surface again (acne), and rays
// spawned towards the inside of a closed box never escape through its edges or corners.
TEST_P(ScaleTest, NoSelfIntersectionAndNoLeaks) {
  const float h = GetParam();
  Scene s = closedCube(h);
  EmbreeBvh bvh(s);
  Rng rng(static_cast<uint64_t>(h * 1000) + 17);
  int escaped = 0, reHit = 0;
  for (int i = 0; i < 20000; ++i) {
    // Start anywhere inside, find a wall, then bounce from it many times; the odd start near a
    // corner is the worst case for leaks.
    vec3 o = (vec3(rng.uniform(), rng.uniform(), rng.uniform()) * 2.f - 1.f) * (h * 0.999f);
    Ray ray{o, sampleUniformSphere(vec2{rng.uniform(), rng.uniform()})};
    for (int bounce = 0; bounce < 8; ++bounce) {
      RayHit rh;
      if (!bvh.intersect(ray, &rh)) {
        ++escaped;
        break;
      }
      SurfaceHit sh = makeSurfaceHit(s, ray, rh);
      // Reflect into the box: cosine lobe around the inward normal, including grazing angles.
      vec3 dir = sh.shading.toWorld(sampleCosineHemisphere(vec2{rng.uniform(), rng.uniform()}));
      Ray next = spawnRay(sh, dir);
      RayHit again;
      if (bvh.intersect(next, &again) && again.triangle / 2 == rh.triangle / 2)
        ++reHit;  // same face
      // Transmission through the wall: outside a convex box there is nothing left to hit.
      if (bvh.intersect(spawnRay(sh, -dir), &again)) ++reHit;
      ray = next;
    }
  }
  EXPECT_EQ(escaped, 0);
  EXPECT_EQ(reHit, 0);
}

INSTANTIATE_TEST_SUITE_P(Scales, ScaleTest, ::testing::Values(1e-3f, 1.f, 1e3f, 1e5f));

}  // namespace
}  // namespace quartet

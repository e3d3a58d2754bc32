// Meshes drawn more than once are stored once and placed by instances (scene/instances.h). The
// flattened layout of the same file is the reference: rays hit the same points with the same
// shading under rotation, non-uniform scale and mirroring; an instanced emitter is one light per
// instance with its flattened power, sampled with densities that MIS can reproduce from a hit.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "camera/surface_curvature.h"
#include "gltf_builder.h"
#include "sampling/rng.h"
#include "sampling/warp.h"
#include "scene/embree_bvh.h"
#include "scene/light_sampler.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

using test::GltfBuilder;

nlohmann::json trsNode(int mesh, vec3 t, glm::quat r, vec3 s) {
  return {{"mesh", mesh},
          {"translation", {t.x, t.y, t.z}},
          {"rotation", {r.x, r.y, r.z, r.w}},
          {"scale", {s.x, s.y, s.z}}};
}

// A bent emissive sheet: a triangle of area ½ in the xy plane and one of area 1 in the xz plane,
// so the emitter pmf is ⅓ : ⅔ and a non-uniform scale changes the areas by different factors (6
// and 8 under (2, 3, 4)).
int addTentMesh(GltfBuilder& b, int material) {
  const int pos =
      b.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 2}, {1, 0, 0}});
  const int nrm = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}});
  const int uv = b.addVec2({{0, 0}, {1, 0}, {0, 1}, {0, 0}, {0, 1}, {1, 0}});
  return b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, -1, material);
}

// A smooth-shaded bump (normals splayed), so shading normals and curvature see the transform.
int addBumpMesh(GltfBuilder& b) {
  const int pos = b.addPositions({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 0.5f}});
  const float k = 0.4f;
  const int nrm =
      b.addVec3({glm::normalize(vec3(-k, -k, 1)), glm::normalize(vec3(k, -k, 1)),
                 glm::normalize(vec3(k, k, 1)), glm::normalize(vec3(-k, k, 1)), vec3(0, 0, 1)});
  const int uv = b.addVec2({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0.5f}});
  const int idx = b.addIndicesU16({0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4});
  return b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, idx);
}

// A floor drawn once (baked) and two meshes drawn three and two times: identity-like, rotated
// with a non-uniform scale, and mirrored.
GltfBuilder mixedScene() {
  GltfBuilder b = test::litBuilder();
  const int floorMesh = b.addQuadMesh();
  b.addNode({{"mesh", floorMesh}, {"translation", {-10, -10, -1}}, {"scale", {20, 20, 1}}});
  const int bump = addBumpMesh(b);
  const float h = std::sqrt(0.5f);
  b.addNode(trsNode(bump, {0, 0, 0}, {1, 0, 0, 0}, {1, 1, 1}));
  b.addNode(trsNode(bump, {4, 0, 1}, {h, h, 0, 0}, {2, 0.5f, 3}));
  b.addNode(trsNode(bump, {-4, 1, 0}, {h, 0, 0, h}, {1, -1.5f, 1}));
  const int lamp = addTentMesh(b, b.addMaterial({{"emissiveFactor", {1, 0.5, 0.25}}}));
  b.addNode(trsNode(lamp, {0, 3, 2}, {1, 0, 0, 0}, {1, 1, 1}));
  b.addNode(trsNode(lamp, {2, -3, 2}, {h, 0, h, 0}, {-2, 3, 4}));
  test::rootsAll(b);
  return b;
}

const Scene& instanced() {
  static const Scene s = test::load(mixedScene(), "instancing-instanced");
  return s;
}
const Scene& flattened() {
  static const Scene s =
      test::load(mixedScene(), "instancing-flattened", GeometryLayout::Flattened);
  return s;
}

TEST(Instancing, RepeatedMeshesAreStoredOnceAndDrawnByInstances) {
  const Scene& in = instanced();
  const Scene& flat = flattened();
  ASSERT_EQ(in.meshes.size(), 2u);
  EXPECT_EQ(in.instances.size(), 5u);
  EXPECT_EQ(in.worldTriangleCount(), 2u);  // the floor
  EXPECT_EQ(in.triangles.size(), 2u + 4u + 2u);
  EXPECT_TRUE(flat.meshes.empty() && flat.instances.empty());
  EXPECT_EQ(flat.triangles.size(), 2u + 3u * 4u + 2u * 2u);
  EXPECT_EQ(in.drawnTriangleCount(), flat.triangles.size());
  EXPECT_TRUE(in.instances[2].mirrored);
  EXPECT_TRUE(in.instances[4].mirrored);
  EXPECT_FALSE(in.instances[1].mirrored);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(in.bounds.lo[a], flat.bounds.lo[a], 1e-5f);
    EXPECT_NEAR(in.bounds.hi[a], flat.bounds.hi[a], 1e-5f);
  }
}

// Random rays through the scene hit both layouts at the same points, with the same surface.
TEST(Instancing, HitsAndShadingMatchTheFlattenedSceneUnderAnyTransform) {
  const Scene& in = instanced();
  const Scene& flat = flattened();
  const EmbreeBvh bvhIn(in), bvhFlat(flat);
  Rng rng(17);
  int hits = 0, instancedHits = 0, mirroredHits = 0, mismatched = 0;
  const int kRays = 40000;
  for (int i = 0; i < kRays; ++i) {
    const vec3 o(rng.uniform() * 16 - 8, rng.uniform() * 16 - 8, rng.uniform() * 8 - 1);
    const Ray ray{o, sampleUniformSphere({rng.uniform(), rng.uniform()}), 0.f, kInfinity};
    RayHit a, b;
    const bool ha = bvhIn.intersect(ray, &a), hb = bvhFlat.intersect(ray, &b);
    // Rays grazing a shared edge may land on either side of it in the two BVHs.
    if (ha != hb || (ha && std::fabs(a.t - b.t) > 1e-4f * (1.f + b.t))) {
      ++mismatched;
      continue;
    }
    if (!ha) continue;
    ++hits;
    const SurfaceHit sa = makeSurfaceHit(in, ray, a), sb = makeSurfaceHit(flat, ray, b);
    if (a.instance != kNoInstance) {
      ++instancedHits;
      mirroredHits += in.instances[a.instance].mirrored;
    }
    EXPECT_LT(glm::length(sa.p - sb.p), 1e-4f * (1.f + glm::length(sb.p)));
    EXPECT_GT(glm::dot(sa.ng, sb.ng), 0.9999f) << "ray " << i;
    EXPECT_GT(glm::dot(sa.shading.n, sb.shading.n), 0.9999f)
        << "ray " << i << " instance " << a.instance << " tri " << a.triangle << "/" << b.triangle
        << " b " << a.b1 << "," << a.b2 << " / " << b.b1 << "," << b.b2 << " ng " << sa.ng.x << ","
        << sa.ng.y << "," << sa.ng.z << " ns " << sa.shading.n.x << "," << sa.shading.n.y << ","
        << sa.shading.n.z << " vs " << sb.shading.n.x << "," << sb.shading.n.y << ","
        << sb.shading.n.z;
    EXPECT_EQ(sa.frontFace, sb.frontFace) << "ray " << i;
    EXPECT_EQ(sa.light >= 0, sb.light >= 0) << "ray " << i;
    EXPECT_EQ(sa.material, sb.material);
    EXPECT_NEAR(sa.uv0.x, sb.uv0.x, 1e-4f);
    EXPECT_NEAR(sa.uv0.y, sb.uv0.y, 1e-4f);
    EXPECT_GE(sa.errorMagnitude, 0.5f * sb.errorMagnitude);
    if (HasFailure()) return;
  }
  EXPECT_LT(mismatched, kRays / 1000);
  EXPECT_GT(instancedHits, 1000);
  EXPECT_GT(mirroredHits, 200);
  EXPECT_GT(hits - instancedHits, 1000);  // the baked floor
}

TEST(Instancing, AnInstancedEmitterIsOneLightWithTheFlattenedPower) {
  const Scene& in = instanced();
  const Scene& flat = flattened();
  int instanceLights = 0;
  for (const Light& l : in.lights) instanceLights += l.instance != kNoInstance;
  EXPECT_EQ(instanceLights, 2);
  EXPECT_EQ(flat.lights.size(), 1u + 2u * 2u);  // the point light and four triangles
  EXPECT_NEAR(in.lightPower.total(), flat.lightPower.total(), 1e-5 * flat.lightPower.total());
}

// The density sampleLightLi reports for a point on an instanced emitter is the one
// areaLightLiPdf recomputes from a ray that hits that point: the MIS weights of NEE and of BSDF
// rays then sum to one.
TEST(Instancing, LightSampleDensitiesAreReproducedFromHits) {
  const Scene& in = instanced();
  const EmbreeBvh bvh(in);
  Rng rng(5);
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    const vec3 ref(rng.uniform() * 6 - 3, rng.uniform() * 6 - 3, -0.9f);
    LightLiSample ls;
    if (!sampleLightLi(in, ref, rng.uniform(), {rng.uniform(), rng.uniform()}, &ls) || ls.delta)
      continue;
    const Ray ray{ref, ls.wi, 0.f, kInfinity};
    RayHit rh;
    if (!bvh.intersect(ray, &rh)) continue;
    const SurfaceHit hit = makeSurfaceHit(in, ray, rh);
    if (hit.light < 0 || glm::length(hit.p - ls.pLight) > 1e-4f) continue;  // occluded
    ++checked;
    EXPECT_NEAR(areaLightLiPdf(in, hit, ref), ls.pdf, 1e-3f * ls.pdf);
    test::expectVecNear(areaLightLe(in, hit, -ls.wi), ls.Li, 1e-5f);
    if (HasFailure()) return;
  }
  EXPECT_GT(checked, 200);
}

// E[luminance(β)] of emitted photons is the emitters' total flux (light_sampler.h: β = Le·|cos| /
// (pmf·pdfPos·pdfDir)). Under the (−2, 3, 4) instance the per-triangle pmf (object-space areas
// 1:2) is not proportional to the drawn areas (3:8), so β varies and a wrong density would show
// as a biased mean. Tolerance: 5 standard errors of the mean over the samples.
TEST(Instancing, EmittedPhotonsCarryTheFlattenedFlux) {
  const Scene& in = instanced();
  const Scene& flat = flattened();
  auto emittedFlux = [](const Scene& s) {
    Rng rng(99);
    double sum = 0.0, sum2 = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      LightLeSample le;
      double v = 0.0;
      if (sampleLightLe(s, rng.uniform(), {rng.uniform(), rng.uniform()},
                        {rng.uniform(), rng.uniform()}, &le))
        v = luminance(le.beta);
      sum += v;
      sum2 += v * v;
    }
    const double mean = sum / n;
    return std::pair(mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / (n - 1)));
  };
  const auto [meanIn, errIn] = emittedFlux(in);
  const auto [meanFlat, errFlat] = emittedFlux(flat);
  EXPECT_NEAR(meanIn, in.lightPower.total(), 5 * errIn);
  // Flattened, β is constant per emitter up to float rounding.
  EXPECT_NEAR(meanFlat, flat.lightPower.total(), 5 * errFlat + 1e-6 * flat.lightPower.total());
  EXPECT_GT(errIn, 0.0);  // the instanced sampler's β does vary: the check above has teeth
}

// A curved prototype under a scale reports the curvature and normals of the surface as drawn
// (the disc kernel's thickness and the ray differentials read them).
TEST(Instancing, CurvatureSeesTheTransform) {
  const Scene& in = instanced();
  const Scene& flat = flattened();
  const EmbreeBvh bvhIn(in), bvhFlat(flat);
  int compared = 0;
  for (uint32_t target : {1u, 2u}) {
    const Instance& inst = in.instances[target];
    // Towards the bump's apex (object (0.3, 0.2, 0.3)) from its front side.
    const vec3 apex = inst.linear * vec3(0.3f, 0.2f, 0.3f) + inst.translation;
    const vec3 up = glm::normalize(inst.normal * vec3(0, 0, 1));
    const Ray ray{apex + 2.f * up, -up, 0.f, kInfinity};
    RayHit a, b;
    ASSERT_TRUE(bvhIn.intersect(ray, &a));
    ASSERT_TRUE(bvhFlat.intersect(ray, &b));
    ASSERT_EQ(a.instance, target);
    const SurfaceCurvature ca = triangleCurvature(in, a.instance, a.triangle);
    const SurfaceCurvature cb = triangleCurvature(flat, kNoInstance, b.triangle);
    EXPECT_GT(cb.curvature, 0.f);
    EXPECT_NEAR(ca.curvature, cb.curvature, 1e-4f * cb.curvature);
    EXPECT_NEAR(ca.edge, cb.edge, 1e-5f * cb.edge);
    const PlacedTriangle pa = placedTriangle(in, a.instance, a.triangle);
    const PlacedTriangle pb = placedTriangle(flat, kNoInstance, b.triangle);
    // The flattened copy of a mirrored instance swaps corners 1 and 2 (its winding is restored
    // in the triangle; the instance keeps the prototype's and negates the cross product).
    const bool swapped = inst.mirrored;
    for (int v = 0; v < 3; ++v) {
      const int w = swapped && v > 0 ? 3 - v : v;
      test::expectVecNear(pa.p[v], pb.p[w], 1e-5f);
      EXPECT_GT(glm::dot(pa.n[v], pb.n[w]), 0.9999f) << "vertex " << v;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 2);
}

// A 64 × 64-quad grid under 400 000 EXT_mesh_gpu_instancing instances: 3.3·10⁹ triangles flattened
// (inside 32-bit indices) would need some 400 GB, which the loader refuses in one line before
// allocating any of it; instanced it is one grid and 400 000 placements (~0.2 GB).
TEST(Instancing, TheMemoryCheckCountsInstancesAtTheirRealCost) {
  GltfBuilder b = test::litBuilder();
  const int n = 64;
  std::vector<vec3> pos;
  std::vector<uint32_t> idx;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) pos.emplace_back(float(i) / n, float(j) / n, 0.f);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, c = a + n + 2;
      idx.insert(idx.end(), {a, a + 1, c, a, c, a + n + 1});
    }
  const int mesh = b.addMesh({{"POSITION", b.addPositions(pos)}}, b.addIndicesU32(idx));
  const size_t count = 400000;
  std::vector<vec3> t(count);
  for (size_t i = 0; i < count; ++i) t[i] = vec3(float(i % 1000), float(i / 1000), 0.f);
  b.addNode({{"mesh", mesh},
             {"extensions",
              {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", b.addVec3(t)}}}}}}}});
  b.useExtension("EXT_mesh_gpu_instancing", true);
  test::rootsAll(b);
  const std::string path = b.writeGltf(test::scratchDir("instancing-memory") + "/scene.gltf");
  std::string error;
  try {
    loadGltfScene(path, {}, GeometryLayout::Flattened);
  } catch (const SceneError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("3276800000 triangles to store with instances flattened"), std::string::npos)
      << error;
  EXPECT_NE(error.find("GB of memory, more than the"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  const Scene in = loadGltfScene(path);
  EXPECT_EQ(in.instances.size(), count);
  EXPECT_EQ(in.triangles.size(), size_t(2 * n * n));
  EXPECT_EQ(in.drawnTriangleCount(), uint64_t(count) * 2 * n * n);
}

// Embree traces an instance in its prototype's space: a collapsing transform (scale 0, or a flat
// axis) would hand it invalid rays, which Debian's Embree asserts on. Such draws are baked
// instead, where their collapsed triangles are dropped as degenerate; the others stay instances.
TEST(Instancing, SingularDrawsAreBakedAndRaysStayValid) {
  GltfBuilder b = test::litBuilder();
  const int bump = addBumpMesh(b);
  b.addNode(trsNode(bump, {0, 0, 0}, {1, 0, 0, 0}, {1, 1, 1}));
  b.addNode(trsNode(bump, {3, 0, 0}, {1, 0, 0, 0}, {1, 1, 1}));
  b.addNode(trsNode(bump, {6, 0, 0}, {1, 0, 0, 0}, {0, 0, 0}));
  b.addNode(trsNode(bump, {9, 0, 0}, {1, 0, 0, 0}, {1, 1, 0}));  // flattened into z = 0
  test::rootsAll(b);
  const Scene s = test::load(b, "instancing-singular");
  EXPECT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.worldTriangleCount(), 4u);  // the flat copy's four faces; the zero one dropped
  const EmbreeBvh bvh(s);
  Rng rng(3);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const vec3 o(rng.uniform() * 12 - 1, rng.uniform() * 4 - 2, 2.f);
    RayHit h;
    hits += bvh.intersect(Ray{o, glm::normalize(vec3(0.1f, 0.05f, -1.f)), 0.f, kInfinity}, &h);
  }
  EXPECT_GT(hits, 100);
}

}  // namespace
}  // namespace quartet

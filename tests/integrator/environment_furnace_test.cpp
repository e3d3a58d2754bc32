// The environment light in every method, against closed forms:
//  - white furnace: diffuse spheres of albedo 1 (specular 0) under a constant environment L:
//    every pixel is L, whatever the interreflections between the spheres (depth 100, so the
//    truncation is negligible). Exercises camera rays that escape, next-event estimation of the
//    environment with MIS against BSDF samples, photons emitted from its disc (β), and — with
//    direct light by photons — k = 1 photons.
//  - grey sphere: one convex sphere of albedo 0.5 sees only the environment, so its pixels are
//    0.5 L exactly and the background L.
// Tolerances: 4 standard errors across independent runs (seeds), plus the density estimate's
// bias on the tessellated spheres at early radii for the photon methods (1%, as
// tests/integrator/furnace_test.cpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

namespace fs = std::filesystem;

struct Sphere {
  vec3 centre;
  float radius;
};

// A glTF of smooth UV spheres of one diffuse material (specular 0: Lambert only), no lights, and
// a camera at (0, 0, 6) looking down −Z.
std::string writeSpheres(const std::string& name, const std::vector<Sphere>& spheres,
                         float albedo) {
  std::vector<float> data;  // positions, then normals, then indices as floats' bits
  std::vector<vec3> p, n;
  std::vector<uint32_t> idx;
  const int nu = 96, nv = 48;
  for (const Sphere& s : spheres) {
    const uint32_t base = static_cast<uint32_t>(p.size());
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) {
        const float th = kPi * j / nv, ph = 2.f * kPi * i / nu;
        const vec3 d(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
        n.push_back(d);
        p.push_back(s.centre + s.radius * d);
      }
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const uint32_t a = base + j * (nu + 1) + i, b = a + nu + 1;
        if (j > 0) idx.insert(idx.end(), {a, a + 1, b});  // no degenerate pole triangles
        if (j < nv - 1) idx.insert(idx.end(), {a + 1, b + 1, b});
      }
  }
  std::string bin;
  auto append = [&](const void* d, size_t bytes) {
    bin.append(static_cast<const char*>(d), bytes);
  };
  append(p.data(), p.size() * sizeof(vec3));
  append(n.data(), n.size() * sizeof(vec3));
  append(idx.data(), idx.size() * 4);
  vec3 lo(1e30f), hi(-1e30f);
  for (vec3 q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
  // Per process: ctest runs each case (and its ASan copy) as its own process, concurrently.
  const fs::path dir =
      fs::temp_directory_path() / ("quartet-envfurnace-" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  std::ofstream(dir / "scene.bin", std::ios::binary) << bin;
  const size_t vb = p.size() * sizeof(vec3);
  nlohmann::json doc = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_materials_specular"}},
      {"buffers", {{{"byteLength", bin.size()}, {"uri", "scene.bin"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", vb}},
        {{"buffer", 0}, {"byteOffset", vb}, {"byteLength", vb}},
        {{"buffer", 0}, {"byteOffset", 2 * vb}, {"byteLength", idx.size() * 4}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", p.size()},
         {"type", "VEC3"},
         {"min", {lo.x, lo.y, lo.z}},
         {"max", {hi.x, hi.y, hi.z}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", n.size()}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5125}, {"count", idx.size()}, {"type", "SCALAR"}}}},
      {"materials",
       {{{"pbrMetallicRoughness",
          {{"baseColorFactor", {albedo, albedo, albedo, 1.0}},
           {"metallicFactor", 0.0},
           {"roughnessFactor", 1.0}}},
         {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0.0}}}}}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"material", 0}}}}}}},
      {"cameras",
       {{{"type", "perspective"},
         {"perspective", {{"yfov", 0.7}, {"znear", 0.01}, {"aspectRatio", 1.0}}}}}},
      {"nodes", {{{"mesh", 0}}, {{"camera", 0}, {"translation", {0.0, 0.0, 6.0}}}}},
      {"scenes", {{{"nodes", {0, 1}}}}},
      {"scene", 0}};
  std::ofstream(dir / "scene.gltf") << doc.dump();
  return (dir / "scene.gltf").string();
}

constexpr float kSky = 0.8f;

struct Loaded {
  Scene scene;
  std::unique_ptr<EmbreeBvh> bvh;
  Camera camera;
  Loaded(const std::string& path, vec3 sky)
      : scene(loadGltfScene(path,
                            [&] {
                              EnvironmentSettings e;
                              e.color = sky;
                              return e;
                            }())),
        bvh(std::make_unique<EmbreeBvh>(scene)),
        camera(selectCamera(scene, "", nullptr)) {}
};

const Loaded& whiteFurnace() {
  // Three spheres close together: light bounces between them many times before escaping.
  static Loaded l(
      writeSpheres("white", {{{-1.05f, 0, 0}, 1.f}, {{1.05f, 0, 0}, 1.f}, {{0, 1.6f, -0.6f}, 0.9f}},
                   1.f),
      vec3(kSky));
  return l;
}

const Loaded& greySphere() {
  static Loaded l(writeSpheres("grey", {{{0, 0, 0}, 1.5f}}, 0.5f), vec3(kSky, 0.5f * kSky, kSky));
  return l;
}

struct Spread {
  double mean = 0, stdErr = 0;
};
Spread spreadOf(const std::vector<double>& v) {
  double s = 0, s2 = 0;
  for (double x : v) s += x, s2 += x * x;
  const double n = static_cast<double>(v.size());
  Spread r;
  r.mean = s / n;
  r.stdErr = std::sqrt(std::max(0.0, (s2 / n - r.mean * r.mean) / (n - 1)));
  return r;
}

std::vector<float> renderMethod(const Loaded& l, const std::string& method, DirectLight direct,
                                uint64_t seed, int size) {
  if (method == "pt") {
    PathTracerSettings s;
    s.width = s.height = size;
    s.seed = seed;
    PathTracer pt(l.scene, *l.bvh, l.camera, s);
    for (int i = 0; i < 16; ++i) pt.renderPass();
    return pt.film().meanRgb();
  }
  PhotonSettings s;
  s.width = s.height = size;
  s.photonsPerIteration = 40000;
  s.seedCandidates = 4000;
  s.direct = direct;
  s.seed = seed;
  PhotonIntegrator integrator(l.scene, *l.bvh, l.camera, method, s);
  for (int i = 0; i < 6; ++i) integrator.runIteration();
  return integrator.radiance();
}

struct Case {
  const char* method;
  DirectLight direct;
};

// 1 for pixels whose four corners' rays all hit a sphere, 0 where all four miss, −1 on the rims
// (which mix the two and are left out).
std::vector<int> pixelLabels(const Loaded& l, int size) {
  std::vector<int> label(size * size, -1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      int hits = 0;
      for (int k = 0; k < 4; ++k) {
        const vec2 film((x + (k & 1)) / float(size), (y + (k >> 1)) / float(size));
        RayHit rh;
        hits += l.bvh->intersect(l.camera.generateRay(film, 1.f), &rh);
      }
      label[y * size + x] = hits == 4 ? 1 : hits == 0 ? 0 : -1;
    }
  return label;
}

// Green-channel means over the sphere and the sky pixels of four independent runs.
void expectSphereAndSky(const Loaded& l, const Case& c, double sphereExpected, double skyExpected,
                        uint64_t seed) {
  constexpr int kSize = 24;
  const std::vector<int> label = pixelLabels(l, kSize);
  std::vector<double> sphere, sky;
  for (uint64_t run = 0; run < 4; ++run) {
    const std::vector<float> rgb = renderMethod(l, c.method, c.direct, seed + run, kSize);
    double s[2] = {0, 0};
    int n[2] = {0, 0};
    for (int p = 0; p < kSize * kSize; ++p)
      if (label[p] >= 0) s[label[p]] += rgb[3 * p + 1], ++n[label[p]];
    ASSERT_GT(n[0], 50);
    ASSERT_GT(n[1], 100);
    sky.push_back(s[0] / n[0]);
    sphere.push_back(s[1] / n[1]);
  }
  const Spread sp = spreadOf(sphere), bg = spreadOf(sky);
  const double bias = std::string(c.method) == "pt" ? 0.0 : 0.01 * sphereExpected;
  EXPECT_NEAR(sp.mean, sphereExpected, 4 * sp.stdErr + bias + 1e-4)
      << c.method << " stdErr " << sp.stdErr;
  EXPECT_NEAR(bg.mean, skyExpected, 1e-4) << "camera rays that escape see the sky exactly";
}

class EnvironmentFurnace : public ::testing::TestWithParam<Case> {};

TEST_P(EnvironmentFurnace, WhiteSpheresDisappear) {
  expectSphereAndSky(whiteFurnace(), GetParam(), kSky, kSky, 300);
}

TEST_P(EnvironmentFurnace, GreySphereReflectsHalfTheSky) {
  const double green = 0.5 * kSky;  // the sky's green channel
  expectSphereAndSky(greySphere(), GetParam(), 0.5 * green, green, 500);
}

// The viewer's re-lighting (scene tier): a scene lit only by its environment refuses to lose it
// and stays as it was; another environment replaces the old one's emitter, power and effect.
TEST(SetEnvironment, ReplacesTheSkyAndRefusesToLeaveTheSceneUnlit) {
  EnvironmentSettings grey;
  grey.color = vec3(0.5f);
  Scene s = loadGltfScene(writeSpheres("relight", {{{0, 0, 0}, 1.f}}, 0.5f), grey);
  ASSERT_EQ(s.lights.size(), 1u);
  try {
    setEnvironment(s, EnvironmentSettings{});
    ADD_FAILURE() << "an unlit scene was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no lights without an environment"), std::string::npos);
  }
  ASSERT_TRUE(s.environment);
  EXPECT_EQ(s.lights.size(), 1u);
  EXPECT_TRUE(s.effects.has(Effect::EnvironmentLight));
  EnvironmentSettings bright;
  bright.color = vec3(2.f);
  setEnvironment(s, bright);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.environmentLight, 0);
  EXPECT_NEAR(s.environment->meanRadiance().g, 2.f, 1e-5f);
  EXPECT_NEAR(s.lightPower.pmf(0), 1.f, 1e-6f);
}

INSTANTIATE_TEST_SUITE_P(
    Methods, EnvironmentFurnace,
    ::testing::Values(Case{"pt", DirectLight::NextEvent}, Case{"sppm", DirectLight::NextEvent},
                      Case{"sppm", DirectLight::Photons}, Case{"rapt", DirectLight::NextEvent},
                      Case{"fourchain", DirectLight::NextEvent},
                      Case{"fourchain", DirectLight::Photons}),
    [](const auto& info) {
      std::string n = std::string(info.param.method) +
                      (info.param.direct == DirectLight::Photons ? "_photons" : "_nee");
      return n;
    });

}  // namespace
}  // namespace quartet

// Scenes made in Blender 3.4 and exported by its own glTF exporter (assets/blender, made by
// tools/blender/make_scenes.py with their Cycles references) render as Cycles renders them:
// image mean within 5% and the mean over the pixels of every object
// within 10%, for the path tracer and the photon methods. The script makes the two renderers'
// models agree (its header says how: Lambert for specular-0 surfaces, one-sided emitters as closed
// boxes, delta lights, glTF's absorption coefficient in Cycles' terms); what differs is listed
// in assets/blender/README.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "io/exr_io.h"
#include "io/json_io.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

constexpr int kWidth = 160, kHeight = 90;  // the Cycles references' size (16:9)

// The world the script lit a scene with (scenes.json "environment"), in Quartet's terms: glTF
// cannot carry it, so the test passes it as a user passes --environment.
EnvironmentSettings blenderWorld(const std::string& name) {
  const nlohmann::json scenes = readJson(std::string(QUARTET_ASSETS_DIR) + "/blender/scenes.json");
  EnvironmentSettings e;
  if (!scenes.contains(name) || !scenes[name].contains("environment")) return e;
  const nlohmann::json& w = scenes[name]["environment"];
  e.file = std::string(QUARTET_ASSETS_DIR) + "/blender/" + w.at("file").get<std::string>();
  e.strength = w.at("strength").get<float>();
  e.rotationDegrees = w.at("rotationDegrees").get<float>();
  return e;
}

struct BlenderScene {
  Scene scene;
  std::unique_ptr<EmbreeBvh> bvh;
  Camera camera;
  Image cycles;
  explicit BlenderScene(const std::string& name, const EnvironmentSettings& world)
      : scene(loadGltfScene(std::string(QUARTET_ASSETS_DIR) + "/blender/" + name + ".glb", world)),
        bvh(std::make_unique<EmbreeBvh>(scene)),
        camera(selectCamera(scene, "", nullptr)),
        cycles(readExr(std::string(QUARTET_ASSETS_DIR) + "/blender/" + name + ".cycles.exr")) {}
};

const BlenderScene& blenderScene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<BlenderScene>> loaded;
  auto& slot = loaded[name];
  if (!slot) slot = std::make_unique<BlenderScene>(name, blenderWorld(name));
  return *slot;
}

// Mean of the three channels over the pixels where mask[p] is true.
double maskedMean(const std::vector<float>& rgb, const std::vector<int>& label, int which) {
  double sum = 0;
  size_t n = 0;
  for (size_t p = 0; p < label.size(); ++p)
    if (which < 0 || label[p] == which) {
      sum += rgb[3 * p] + rgb[3 * p + 1] + rgb[3 * p + 2];
      ++n;
    }
  return n ? sum / (3.0 * n) : 0.0;
}

// The material each pixel's centre ray hits first (−1: nothing): an object-by-object view of
// the image in which a wrong absorption, light or texture shows undiluted by the rest.
std::vector<int> firstHitMaterials(const BlenderScene& bs) {
  std::vector<int> label(size_t(kWidth) * kHeight, -1);
  const float aspect = float(kWidth) / float(kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Ray ray = bs.camera.generateRay({(x + 0.5f) / kWidth, (y + 0.5f) / kHeight}, aspect);
      RayHit hit;
      if (bs.bvh->intersect(ray, &hit))
        label[size_t(y) * kWidth + x] = int(bs.scene.triMaterial[hit.triangle]);
    }
  return label;
}

// Tolerances: the model differences the script could not remove are below 1% of the mean
// (measured: every method within 0.4% on both scenes), the Cycles references' own noise at
// 4096 samples is below 0.1%; per object, measured, pt lies within 2.3% of Cycles at 64 spp and
// the photon methods within 4.7% after 20 iterations × 2·10⁴ paths (their early radii blur light
// across an object's silhouette: the glass spheres, the cubes). 5% for the image and 10% per object
// (≥ 100 pixels) therefore fail on a model or unit error (a light 683× too bright, absorption
// ignored — the tinted sphere then reads 1.5–1.6× Cycles — a mirrored camera) and on nothing else.
//
// The photon methods' figures are medians over three independent runs: one run of an MCMC method
// after 20 iterations can hold a rare outlier — on blender-environment, fourchain with seed 12
// put 23 (Cycles: 0.46) into one sphere pixel, +21% on the sphere's mean, while seeds 13–15 read
// within 2% and the same run after 200 iterations within 1% — which says nothing about the model.
// A median of three fails on a systematic error all the same.
void expectMatchesCycles(const BlenderScene& bs, const std::vector<std::vector<float>>& runs,
                         const std::string& what) {
  ASSERT_EQ(bs.cycles.width, kWidth);
  ASSERT_EQ(bs.cycles.height, kHeight);
  for (const std::vector<float>& rgb : runs) {
    ASSERT_EQ(rgb.size(), bs.cycles.rgb.size());
    for (float v : rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0.f) << what;
  }
  const std::vector<int> label = firstHitMaterials(bs);
  auto median = [&](int which) {
    std::vector<double> v;
    for (const std::vector<float>& rgb : runs) v.push_back(maskedMean(rgb, label, which));
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double mean = median(-1), ref = maskedMean(bs.cycles.rgb, label, -1);
  EXPECT_NEAR(mean / ref, 1.0, 0.05) << what << ": image mean " << mean << ", Cycles " << ref;
  for (size_t m = 0; m < bs.scene.materials.size(); ++m) {
    if (std::count(label.begin(), label.end(), int(m)) < 100) continue;
    const double q = median(int(m)), r = maskedMean(bs.cycles.rgb, label, int(m));
    EXPECT_NEAR(q / r, 1.0, 0.10) << what << ": pixels of '" << bs.scene.materials[m].name << "' "
                                  << q << ", Cycles " << r;
  }
}

// relMSE (ε = 1e-2) of the two images after a 5 × 5 box filter (32 × 18 pixels): where things
// are, not only how bright — a texture transform or a camera taken the wrong way round moves
// the checker's cells and the sphere's colours to other pixels while every mean stays put.
// Measured for pt at 64 spp: 0.011 (lights: the noisiest, small bright spot and sun patches),
// 0.0009 (glass), 0.0006 (textures); with KHR_texture_transform ignored the textures scene
// gives 0.70, with its normal map ignored 0.0042. The test asks < 0.02 for lights and < 0.002
// for the others.
double boxedRelMse(const std::vector<float>& a, const std::vector<float>& b) {
  constexpr int kBox = 5, w = kWidth / kBox, h = kHeight / kBox;
  double sum = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        double va = 0, vb = 0;
        for (int dy = 0; dy < kBox; ++dy)
          for (int dx = 0; dx < kBox; ++dx) {
            const size_t i = 3 * (size_t(y * kBox + dy) * kWidth + x * kBox + dx) + c;
            va += a[i];
            vb += b[i];
          }
        va /= kBox * kBox;
        vb /= kBox * kBox;
        sum += (va - vb) * (va - vb) / (vb * vb + 1e-2);
      }
  return sum / (3.0 * w * h);
}

std::vector<float> renderPt(const BlenderScene& bs) {
  PathTracerSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.seed = 11;
  PathTracer pt(bs.scene, *bs.bvh, bs.camera, s);
  for (int i = 0; i < 64; ++i) pt.renderPass();
  return pt.film().meanRgb();
}

std::vector<float> renderPhotons(const BlenderScene& bs, const std::string& method, uint64_t seed) {
  PhotonSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.photonsPerIteration = 20000;
  s.seedCandidates = 2000;
  s.seed = seed;
  s.threads = 2;
  PhotonIntegrator integrator(bs.scene, *bs.bvh, bs.camera, method, s);
  for (int i = 0; i < 20; ++i) integrator.runIteration();
  return integrator.radiance();
}

class BlenderScenes : public ::testing::TestWithParam<const char*> {};

TEST_P(BlenderScenes, PathTracerMatchesCycles) {
  const BlenderScene& bs = blenderScene(GetParam());
  const std::vector<float> rgb = renderPt(bs);
  expectMatchesCycles(bs, {rgb}, "pt");
  // The lights scene's small bright spot and sun patches make it the noisiest at 64 spp.
  const double bound = std::string(GetParam()) == "blender-lights" ? 0.02 : 0.002;
  EXPECT_LT(boxedRelMse(rgb, bs.cycles.rgb), bound);
}

TEST_P(BlenderScenes, PhotonMethodsMatchCycles) {
  const BlenderScene& bs = blenderScene(GetParam());
  for (const char* method : {"sppm", "fourchain"}) {
    std::vector<std::vector<float>> runs;
    for (uint64_t seed : {12, 13, 14}) runs.push_back(renderPhotons(bs, method, seed));
    expectMatchesCycles(bs, runs, method);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, BlenderScenes,
                         ::testing::Values("blender-lights", "blender-glass", "blender-textures",
                                           "blender-environment", "blender-materials"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// What the exporter wrote reaches Quartet as each feature: the three punctual light kinds in
// watts (Blender's 200 W point light: 200·683/(4π) cd in the file, 200 W read back), the
// emitting box, the checker texture, one mesh drawn by three nodes under a rotated and scaled
// parent, the smooth sphere's interpolated normals, the 16:9 camera, glass with and without
// KHR_materials_volume.
TEST(BlenderLights, EveryExportedFeatureIsRead) {
  const Scene& s = blenderScene("blender-lights").scene;
  EXPECT_TRUE(s.effects.has(Effect::PointLights));
  EXPECT_TRUE(s.effects.has(Effect::SpotLights));
  EXPECT_TRUE(s.effects.has(Effect::DirectionalLights));
  EXPECT_TRUE(s.effects.has(Effect::AreaLights));
  EXPECT_TRUE(s.effects.has(Effect::Textures));
  EXPECT_TRUE(s.effects.ignoredExtensions.empty());
  float pointPower = 0.f;
  for (const Light& l : s.lights)
    if (l.kind == LightKind::Point) pointPower = l.power;
  EXPECT_NEAR(pointPower, 200.f, 0.5f);
  // Floor and wall (2 + 2), the 48 × 24 UV sphere (48·22·2 + 2·48), the emitting box (12) and
  // the one cube mesh (12) under each of its three nodes: Blender's linked duplicates, stored
  // once and drawn by three instances.
  EXPECT_EQ(s.triangles.size(), 4u + 2208u + 12u + 12u);
  EXPECT_EQ(s.instances.size(), 3u);
  EXPECT_EQ(s.drawnTriangleCount(), 4u + 2208u + 12u + 3u * 12u);
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_NEAR(s.cameras[0].aspectRatio, 16.f / 9.f, 1e-4f);
}

TEST(BlenderGlass, TransmissionWithAndWithoutVolumeIsRead) {
  const Scene& s = blenderScene("blender-glass").scene;
  EXPECT_TRUE(s.effects.has(Effect::DeltaRefraction));
  EXPECT_TRUE(s.effects.has(Effect::Absorption));
  int absorbing = 0, clear = 0;
  for (const Material& m : s.materials)
    if (m.transmission > 0.f) (m.absorbs() ? absorbing : clear)++;
  EXPECT_EQ(absorbing, 1);
  EXPECT_EQ(clear, 1);
}

// The Mapping node reaches Quartet as KHR_texture_transform, the colour attribute as COLOR_0,
// the Normal Map node as a normal texture.
TEST(BlenderTextures, TextureTransformVertexColoursAndNormalMapAreRead) {
  const Scene& s = blenderScene("blender-textures").scene;
  EXPECT_TRUE(s.effects.has(Effect::VertexColors));
  EXPECT_TRUE(s.effects.has(Effect::NormalMaps));
  EXPECT_TRUE(s.effects.has(Effect::Textures));
  EXPECT_TRUE(s.effects.ignoredExtensions.empty());
  bool transformed = false;
  for (const Material& m : s.materials) transformed |= m.baseColorTexture.transformed;
  EXPECT_TRUE(transformed);
  EXPECT_EQ(s.colors.size(), s.positions.size());
}

// The exporter's alphaMode MASK (blend mode "Alpha Clip") and metallicRoughnessTexture reach
// Quartet, and the cut-outs are where Cycles has them: with the mask ignored the plane is a
// solid wall (no holes, no light pattern on the floor behind it) and the image is far off.
TEST(BlenderMaterials, AlphaMaskAndMetallicRoughnessTextureAreRead) {
  const BlenderScene& bs = blenderScene("blender-materials");
  EXPECT_TRUE(bs.scene.effects.has(Effect::AlphaMask));
  EXPECT_TRUE(bs.scene.effects.ignoredExtensions.empty());
  int masked = 0, metallicRoughness = 0;
  for (const Material& m : bs.scene.materials) {
    masked += m.alphaMask && m.baseColorTexture.present() &&
              !bs.scene.textures[m.baseColorTexture.texture].alpha.empty();
    metallicRoughness += m.metallicRoughnessTexture.present();
  }
  EXPECT_EQ(masked, 1);
  EXPECT_EQ(metallicRoughness, 1);
  BlenderScene opaque("blender-materials", {});
  for (Material& m : opaque.scene.materials) m.alphaMask = false;
  opaque.scene.effects.mask &= ~static_cast<uint32_t>(Effect::AlphaMask);
  opaque.bvh = std::make_unique<EmbreeBvh>(opaque.scene);
  const double right = boxedRelMse(renderPt(bs), bs.cycles.rgb);
  const double solid = boxedRelMse(renderPt(opaque), bs.cycles.rgb);
  std::printf("boxed relMSE: mask %.5f, mask ignored %.5f\n", right, solid);
  EXPECT_GT(solid, 5 * right);
}

// Lit by its world alone: the .glb has no light (it loads only with the environment given, and
// says so otherwise), and the mapping's orientation is Blender's — the same map turned the other
// way round (−30° instead of +30°) puts the sun and the magenta band elsewhere.
TEST(BlenderEnvironment, TheWorldAloneLightsItInBlendersOrientation) {
  const BlenderScene& bs = blenderScene("blender-environment");
  EXPECT_TRUE(bs.scene.effects.has(Effect::EnvironmentLight));
  ASSERT_EQ(bs.scene.lights.size(), 1u);
  EXPECT_EQ(bs.scene.lights[0].kind, LightKind::Environment);
  const std::string glb = std::string(QUARTET_ASSETS_DIR) + "/blender/blender-environment.glb";
  try {
    loadGltfScene(glb);
    ADD_FAILURE() << "a scene without lights loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no environment given"), std::string::npos) << e.what();
  }
  EnvironmentSettings turned = blenderWorld("blender-environment");
  turned.rotationDegrees = -turned.rotationDegrees;
  const BlenderScene wrong("blender-environment", turned);
  const double right = boxedRelMse(renderPt(bs), bs.cycles.rgb);
  const double mirrored = boxedRelMse(renderPt(wrong), bs.cycles.rgb);
  std::printf("boxed relMSE: +30 deg %.5f, -30 deg %.5f\n", right, mirrored);
  EXPECT_GT(mirrored, 5 * right);
}

}  // namespace
}  // namespace quartet

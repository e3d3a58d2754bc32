// glTF materials → Material (kind, parameters, extensions) and textures → Texture.
#include <gtest/gtest.h>

#include "gltf_builder.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

using json = nlohmann::json;
using test::expectVecNear;

json pbr(double metallic, double roughness, std::vector<double> base = {0.5, 0.6, 0.7, 1.0}) {
  return {{"baseColorFactor", base}, {"metallicFactor", metallic}, {"roughnessFactor", roughness}};
}

// Loads one quad per material; returns the scene (materials keep their glTF indices).
Scene loadMaterials(const std::vector<json>& materials, const std::string& name,
                    test::GltfBuilder b = test::litBuilder()) {
  for (size_t i = 0; i < materials.size(); ++i) {
    int m = b.addMaterial(materials[i]);
    b.addNode({{"mesh", b.addQuadMesh(m)}, {"translation", {0, 0, -double(i)}}});
  }
  test::rootsAll(b);
  return test::load(b, name);
}

Material loadOne(const json& material, const std::string& name) {
  Scene s = loadMaterials({material}, name);
  EXPECT_GE(s.materials.size(), 1u);
  return s.materials.at(0);
}

TEST(GltfMaterial, KindMapping) {
  struct Case {
    json material;
    MaterialKind kind;
  };
  const Case cases[] = {
      {{{"pbrMetallicRoughness", pbr(0, 0.5)}}, MaterialKind::Plastic},
      {{{"pbrMetallicRoughness", pbr(0, 0.5)},
        {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0}}}}}},
       MaterialKind::Diffuse},
      {{{"pbrMetallicRoughness", pbr(1, 0.5)}}, MaterialKind::Conductor},
      {{{"pbrMetallicRoughness", pbr(1, 0.0)}}, MaterialKind::Mirror},
      // roughness² = 0.0009 < kDeltaAlpha = 1e-3: still a delta lobe.
      {{{"pbrMetallicRoughness", pbr(1, 0.03)}}, MaterialKind::Mirror},
      {{{"pbrMetallicRoughness", pbr(1, 0.04)}}, MaterialKind::Conductor},
      {{{"pbrMetallicRoughness", pbr(0.3, 0.5)}}, MaterialKind::MetalMix},
      {{{"pbrMetallicRoughness", pbr(0, 0)},
        {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1}}}}}},
       MaterialKind::SmoothDielectric},
      {{{"pbrMetallicRoughness", pbr(0, 0.4)},
        {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}}}}},
       MaterialKind::RoughDielectric},
      // Transmission wins over metallic.
      {{{"pbrMetallicRoughness", pbr(1, 0)},
        {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1}}}}}},
       MaterialKind::SmoothDielectric},
  };
  std::vector<json> materials;
  for (const Case& c : cases) materials.push_back(c.material);
  Scene s = loadMaterials(materials, "kinds");
  ASSERT_EQ(s.materials.size(), std::size(cases));
  for (size_t i = 0; i < std::size(cases); ++i)
    EXPECT_EQ(static_cast<int>(s.materials[i].kind), static_cast<int>(cases[i].kind)) << i;
}

TEST(GltfMaterial, CoreParameters) {
  Material m = loadOne({{"name", "painted"},
                        {"pbrMetallicRoughness", pbr(0.25, 0.75, {0.1, 0.2, 0.3, 0.5})},
                        {"doubleSided", true}},
                       "core");
  EXPECT_EQ(m.name, "painted");
  expectVecNear(m.baseColor, {0.1f, 0.2f, 0.3f});
  EXPECT_FLOAT_EQ(m.metallic, 0.25f);
  EXPECT_FLOAT_EQ(m.roughness, 0.75f);
  EXPECT_TRUE(m.doubleSided);
  EXPECT_FLOAT_EQ(m.ior, 1.5f);
  EXPECT_FLOAT_EQ(m.transmission, 0.f);
  EXPECT_FALSE(m.emissive());
}

TEST(GltfMaterial, ExtensionParameters) {
  json ext = {
      {"KHR_materials_ior", {{"ior", 1.33}}},
      {"KHR_materials_specular",
       {{"specularFactor", 0.5}, {"specularColorFactor", {0.9, 0.8, 0.7}}}},
      {"KHR_materials_transmission", {{"transmissionFactor", 1}}},
      {"KHR_materials_volume",
       {{"thicknessFactor", 2},
        {"attenuationDistance", 0.5},
        {"attenuationColor", {0.5, 0.25, 1}}}},
  };
  Material m = loadOne({{"pbrMetallicRoughness", pbr(0, 0)}, {"extensions", ext}}, "ext");
  EXPECT_FLOAT_EQ(m.ior, 1.33f);
  EXPECT_FLOAT_EQ(m.specularFactor, 0.5f);
  expectVecNear(m.specularColor, {0.9f, 0.8f, 0.7f});
  EXPECT_FLOAT_EQ(m.transmission, 1.f);
  EXPECT_FLOAT_EQ(m.thickness, 2.f);
  EXPECT_FLOAT_EQ(m.attenuationDistance, 0.5f);
  expectVecNear(m.attenuationColor, {0.5f, 0.25f, 1.f});
  EXPECT_TRUE(m.absorbs());
  EXPECT_EQ(m.kind, MaterialKind::SmoothDielectric);
}

TEST(GltfMaterial, IntegerValuedExtensionNumbers) {
  // Integers in JSON are not IsReal() in tinygltf: they must still be read.
  json ext = {{"KHR_materials_ior", {{"ior", 2}}},
              {"KHR_materials_emissive_strength", {{"emissiveStrength", 3}}}};
  Material m = loadOne({{"emissiveFactor", {1, 0.5, 0}}, {"extensions", ext}}, "ints");
  EXPECT_FLOAT_EQ(m.ior, 2.f);
  expectVecNear(m.emission, {3.f, 1.5f, 0.f});
}

TEST(GltfMaterial, PartialTransmissionWarns) {
  Scene s = loadMaterials(
      {{{"pbrMetallicRoughness", pbr(0, 0.5)},
        {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 0.5}}}}}}},
      "partial");
  EXPECT_EQ(s.materials[0].kind, MaterialKind::RoughDielectric);
  EXPECT_TRUE(test::hasWarningContaining(s, "fully transmissive"));
}

TEST(GltfMaterial, EmissiveStrengthScalesEmission) {
  Material plain = loadOne({{"emissiveFactor", {0.5, 1, 0.25}}}, "emissive");
  expectVecNear(plain.emission, {0.5f, 1.f, 0.25f});
  Material strong =
      loadOne({{"emissiveFactor", {0.5, 1, 0.25}},
               {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 40.0}}}}}},
              "strength");
  expectVecNear(strong.emission, {20.f, 40.f, 10.f}, 1e-4f);
}

TEST(GltfMaterial, DefaultMaterialFollowsGltfSpec) {
  test::GltfBuilder b = test::litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}});
  test::rootsAll(b);
  Scene s = test::load(b, "default-material");
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[s.triMaterial[0]];
  expectVecNear(m.baseColor, vec3(1.f));
  EXPECT_FLOAT_EQ(m.metallic, 1.f);
  EXPECT_FLOAT_EQ(m.roughness, 1.f);
  EXPECT_EQ(m.kind, MaterialKind::Conductor);
  EXPECT_TRUE(test::hasWarningContaining(s, "default material"));
}

// A 2×2 texture: sRGB bytes 0, 255, 188 (≈0.5 linear), 255 in the red channel.
std::vector<uint16_t> twoByTwoRgba() {
  return {0, 0, 0, 255, 255, 0, 0, 255, 188, 0, 0, 255, 255, 255, 255, 255};
}

int addPngTexture(test::GltfBuilder& b, const std::vector<uint8_t>& png) {
  int image = b.add("images", {{"uri", "data:image/png;base64," + test::base64Encode(png)}});
  json texture = {{"source", image}};
  return b.add("textures", texture);
}

TEST(GltfMaterial, BaseColorTextureDecodedToLinear) {
  test::GltfBuilder b = test::litBuilder();
  int tex = addPngTexture(b, test::encodePng(2, 2, 4, 8, twoByTwoRgba()));
  json material = {
      {"pbrMetallicRoughness",
       {{"baseColorTexture", {{"index", tex}, {"texCoord", 1}}}, {"metallicFactor", 0}}}};
  Scene s = loadMaterials({material}, "texture", b);
  ASSERT_EQ(s.textures.size(), 1u);
  const Texture& t = s.textures[0];
  ASSERT_EQ(t.width, 2);
  ASSERT_EQ(t.height, 2);
  EXPECT_FLOAT_EQ(t.texel(0, 0).r, 0.f);
  EXPECT_FLOAT_EQ(t.texel(1, 0).r, 1.f);
  EXPECT_NEAR(t.texel(0, 1).r, srgbToLinear(188.f / 255.f), 1e-6f);
  EXPECT_NEAR(t.texel(0, 1).r, 0.5f, 0.01f);
  expectVecNear(t.texel(1, 1), vec3(1.f));
  const float meanRed = (0.f + 1.f + srgbToLinear(188.f / 255.f) + 1.f) / 4.f;
  expectVecNear(t.average, {meanRed, 0.25f, 0.25f});
  EXPECT_EQ(s.materials[0].baseColorTexture.texture, 0);
  EXPECT_EQ(s.materials[0].baseColorTexture.texCoord, 1);
  EXPECT_FALSE(s.materials[0].baseColorTexture.transformed);
}

TEST(GltfMaterial, SixteenBitAndRgbTextures) {
  test::GltfBuilder b = test::litBuilder();
  int t16 = addPngTexture(b, test::encodePng(1, 1, 3, 16, {65535, 32768, 0}));
  int t8 = addPngTexture(b, test::encodePng(2, 1, 3, 8, {255, 0, 0, 0, 0, 255}));
  json m16 = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", t16}}}}}};
  json m8 = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", t8}}}}}};
  Scene s = loadMaterials({m16, m8}, "texture16", b);
  ASSERT_EQ(s.textures.size(), 2u);
  expectVecNear(s.textures[0].texel(0, 0), {1.f, srgbToLinear(32768.f / 65535.f), 0.f}, 1e-6f);
  expectVecNear(s.textures[1].texel(0, 0), {1.f, 0.f, 0.f});
  expectVecNear(s.textures[1].texel(1, 0), {0.f, 0.f, 1.f});
  expectVecNear(s.textures[1].average, {0.5f, 0.f, 0.5f});
}

// One image serves as base colour (with KHR_texture_transform) and emission: decoded once as
// sRGB; as metallic-roughness data it is decoded again, linearly. The transform reaches the
// slot as T·R·S (the extension's order) and its texCoord overrides the texture info's.
TEST(GltfMaterial, SharedImageDecodedOncePerEncodingAndTextureTransformRead) {
  test::GltfBuilder b = test::litBuilder();
  int tex = addPngTexture(b, test::encodePng(2, 2, 4, 8, twoByTwoRgba()));
  const double r = 0.3;
  json transformed = {
      {"index", tex},
      {"extensions",
       {{"KHR_texture_transform",
         {{"offset", {0.25, 0.5}}, {"rotation", r}, {"scale", {2, 3}}, {"texCoord", 1}}}}}};
  json m = {{"pbrMetallicRoughness",
             {{"baseColorTexture", transformed},
              {"metallicRoughnessTexture", {{"index", tex}}},
              {"metallicFactor", 1}}},
            {"emissiveTexture", {{"index", tex}}},
            {"emissiveFactor", {1, 1, 1}}};
  Scene s = loadMaterials({m}, "shared-image", b);
  ASSERT_EQ(s.textures.size(), 2u);
  const Material& mat = s.materials[0];
  EXPECT_EQ(mat.baseColorTexture.texture, 0);
  EXPECT_EQ(mat.emissiveTexture.texture, 0);
  EXPECT_EQ(mat.metallicRoughnessTexture.texture, 1);
  // Linear data: the 188 code of texel (0, 1) is 188/255, not its sRGB decoding.
  EXPECT_NEAR(s.textures[1].texel(0, 1).r, 188.f / 255.f, 1e-6f);
  EXPECT_EQ(mat.kind, MaterialKind::MetalMix);  // metalness varies over the surface
  const TextureSlot& t = mat.baseColorTexture;
  EXPECT_TRUE(t.transformed);
  EXPECT_EQ(t.texCoord, 1);
  const vec2 uv = t.uv(vec2(0.f), vec2(1.f, 0.f));
  EXPECT_NEAR(uv.x, 0.25f + 2.f * std::cos(r), 1e-6f);
  EXPECT_NEAR(uv.y, 0.5f - 2.f * std::sin(r), 1e-6f);
  EXPECT_TRUE(s.effects.ignoredExtensions.empty());
  EXPECT_TRUE(s.effects.has(Effect::Textures));
}

// COLOR_0 (normalized unsigned bytes, VEC4) multiplies the base colour; meshes without it read
// white, and the effect is reported.
TEST(GltfMaterial, VertexColoursAreReadAndReported) {
  test::GltfBuilder b = test::litBuilder();
  const int positions = b.addPositions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const std::vector<uint8_t> rgba = {255, 0, 0,   255, 0,   255, 0,   255,
                                     0,   0, 255, 255, 255, 255, 255, 255};
  const int view = b.addBufferView(rgba.data(), rgba.size());
  const int colors = b.addAccessor(view, /*UNSIGNED_BYTE*/ 5121, 4, "VEC4", 0, /*normalized=*/true);
  const int indices = b.addIndicesU8({0, 1, 2, 0, 2, 3});
  b.addNode({{"mesh", b.addMesh({{"POSITION", positions}, {"COLOR_0", colors}}, indices)}});
  b.addNode({{"mesh", b.addQuadMesh()}, {"translation", {0, 0, -1}}});  // no COLOR_0: white
  test::rootsAll(b);
  Scene s = test::load(b, "vertex-colours");
  ASSERT_EQ(s.colors.size(), s.positions.size());
  expectVecNear(s.colors[0], {1.f, 0.f, 0.f});
  expectVecNear(s.colors[2], {0.f, 0.f, 1.f});
  expectVecNear(s.colors.back(), {1.f, 1.f, 1.f});
  EXPECT_TRUE(s.effects.has(Effect::VertexColors));
}

TEST(GltfMaterial, UndecodableTextureIsAnError) {
  test::GltfBuilder b = test::litBuilder();
  int image = b.add("images", {{"uri", "no-such-image.png"}});
  int tex = b.add("textures", {{"source", image}});
  json m = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}};
  try {
    loadMaterials({m}, "missing-image", b);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-image.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quartet

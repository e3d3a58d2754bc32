// Effects sets computed at load, their names, and ignored extensions.
#include <gtest/gtest.h>

#include "gltf_builder.h"
#include "scene/effects.h"

namespace quartet {
namespace {

using json = nlohmann::json;
using Names = std::vector<std::string>;

Scene loadWith(const std::vector<json>& usedMaterials, const std::string& name,
               test::GltfBuilder b = test::litBuilder()) {
  for (size_t i = 0; i < usedMaterials.size(); ++i) {
    int m = b.addMaterial(usedMaterials[i]);
    b.addNode({{"mesh", b.addQuadMesh(m)}, {"translation", {0, 0, -double(i)}}});
  }
  test::rootsAll(b);
  return test::load(b, name);
}

json metalRough(double metallic, double roughness) {
  return {{"pbrMetallicRoughness", {{"metallicFactor", metallic}, {"roughnessFactor", roughness}}}};
}

json glass(double roughness, bool absorbing) {
  json ext = {{"KHR_materials_transmission", {{"transmissionFactor", 1}}}};
  if (absorbing) ext["KHR_materials_volume"] = {{"attenuationDistance", 2}};
  json m = metalRough(0, roughness);
  m["extensions"] = ext;
  return m;
}

TEST(Effects, NamesAreKebabCaseInBitOrder) {
  Effects fx;
  EXPECT_EQ(fx.describe(), "none");
  EXPECT_TRUE(fx.names().empty());
  fx.add(Effect::DirectionalLights);
  fx.add(Effect::Diffuse);
  fx.add(Effect::DeltaRefraction);
  EXPECT_EQ(fx.names(), (Names{"diffuse", "delta-refraction", "directional-lights"}));
  EXPECT_EQ(fx.describe(), "diffuse, delta-refraction, directional-lights");
  EXPECT_STREQ(effectName(Effect::EmissiveTextures), "emissive-textures");
  EXPECT_STREQ(effectName(Effect::RoughRefraction), "rough-refraction");
  EXPECT_STREQ(effectName(Effect::DeltaReflection), "delta-reflection");
}

TEST(Effects, DiffuseAndPointLight) {
  json diffuse = metalRough(0, 1);
  diffuse["extensions"] = {{"KHR_materials_specular", {{"specularFactor", 0}}}};
  Scene s = loadWith({diffuse}, "fx-diffuse");
  EXPECT_EQ(s.effects.names(), (Names{"diffuse", "point-lights"}));
}

TEST(Effects, PlasticConductorMirror) {
  Scene s = loadWith({metalRough(0, 0.5), metalRough(1, 0.5), metalRough(1, 0)}, "fx-metals");
  EXPECT_EQ(s.effects.names(), (Names{"diffuse", "glossy", "delta-reflection", "point-lights"}));
}

TEST(Effects, MetalMixIsDiffuseAndGlossy) {
  Scene s = loadWith({metalRough(0.5, 0.5)}, "fx-mix");
  EXPECT_EQ(s.effects.names(), (Names{"diffuse", "glossy", "point-lights"}));
}

TEST(Effects, DielectricsAndAbsorption) {
  Scene smooth = loadWith({glass(0, false)}, "fx-glass");
  EXPECT_EQ(smooth.effects.names(),
            (Names{"delta-reflection", "delta-refraction", "point-lights"}));
  Scene rough = loadWith({glass(0.5, true)}, "fx-rough-glass");
  EXPECT_EQ(rough.effects.names(), (Names{"rough-refraction", "absorption", "point-lights"}));
}

TEST(Effects, OnlyMaterialsUsedByTrianglesCount) {
  test::GltfBuilder b = test::litBuilder();
  b.addMaterial(glass(0, true));  // defined, never referenced
  Scene s = loadWith({metalRough(1, 0)}, "fx-unused", b);
  EXPECT_EQ(s.effects.names(), (Names{"delta-reflection", "point-lights"}));
}

TEST(Effects, TexturesAndAreaLights) {
  test::GltfBuilder b;
  auto png = test::encodePng(1, 1, 3, 8, {128, 128, 128});
  int image = b.add("images", {{"uri", "data:image/png;base64," + test::base64Encode(png)}});
  int tex = b.add("textures", {{"source", image}});
  json textured = {
      {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}, {"metallicFactor", 0}}}};
  json lamp = {{"emissiveFactor", {1, 1, 1}}, {"emissiveTexture", {{"index", tex}}}};
  Scene s = loadWith({textured, lamp}, "fx-textures", b);
  EXPECT_EQ(s.effects.names(),
            (Names{"diffuse", "glossy", "textures", "emissive-textures", "area-lights"}));
}

TEST(Effects, IgnoredAndRequiredExtensions) {
  test::GltfBuilder b = test::litBuilder();
  b.useExtension("KHR_materials_clearcoat");
  b.useExtension("KHR_materials_ior");  // supported: not recorded
  b.useExtension("KHR_materials_transmission", true);
  Scene s = loadWith({metalRough(0, 0.5)}, "fx-ignored", b);
  EXPECT_EQ(s.effects.ignoredExtensions, (Names{"KHR_materials_clearcoat"}));
  EXPECT_TRUE(test::hasWarningContaining(s, "KHR_materials_clearcoat"));
}

}  // namespace
}  // namespace quartet

// World-space wrappers: the shading-normal correction of Veach 1997 Eq. 5.19 in Importance mode,
// the leak rule (reflection vs transmission judged by the geometric normal), the sampler's
// weight against eval/pdf, and resolveBsdf.
#include <gtest/gtest.h>

#include "bsdf_test_util.h"
#include "material/bsdf_world.h"
#include "sampling/rng.h"
#include "sampling/warp.h"

namespace quartet::testing {
namespace {

// A hit whose shading normal leans 0.3 rad-ish towards +x from the geometric normal +z.
SurfaceHit tiltedHit() {
  SurfaceHit hit;
  hit.ng = vec3(0.f, 0.f, 1.f);
  hit.shading = Frame::fromNormal(glm::normalize(vec3(0.3f, 0.f, 1.f)));
  return hit;
}

vec3 unit(float x, float y, float z) {
  return glm::normalize(vec3(x, y, z));
}

TEST(BsdfWorld, RadianceModeIsFTimesShadingCosine) {
  SurfaceHit hit = tiltedHit();
  BsdfParams p = whiteParams(MaterialKind::Diffuse);
  p.baseColor = vec3(0.6f, 0.4f, 0.2f);
  vec3 wo = unit(-0.2f, 0.1f, 1.f), wi = unit(0.5f, -0.3f, 0.6f);
  vec3 got = bsdfEvalWorld(p, hit, wo, wi, TransportMode::Radiance);
  vec3 want = p.baseColor * kInvPi * glm::dot(wi, hit.shading.n);
  EXPECT_NEAR(got.x, want.x, 1e-6f);
  EXPECT_NEAR(got.z, want.z, 1e-6f);
}

TEST(BsdfWorld, ImportanceModeAppliesShadingNormalCorrection) {
  SurfaceHit hit = tiltedHit();
  const vec3 ns = hit.shading.n, ng = hit.ng;
  for (MaterialKind kind :
       {MaterialKind::Diffuse, MaterialKind::Plastic, MaterialKind::Conductor}) {
    BsdfParams p = whiteParams(kind, 0.6f);
    vec3 wo = unit(-0.7f, 0.2f, 0.5f), wi = unit(0.6f, -0.1f, 0.4f);
    vec3 fLocal =
        bsdfEval(p, hit.shading.toLocal(wo), hit.shading.toLocal(wi), TransportMode::Importance);
    vec3 got = bsdfEvalWorld(p, hit, wo, wi, TransportMode::Importance);
    // f |wi·ns| · |wo·ns||wi·ng| / (|wo·ng||wi·ns|), Veach 1997 Eq. 5.19.
    float correction = std::fabs(glm::dot(wo, ns)) * std::fabs(glm::dot(wi, ng)) /
                       (std::fabs(glm::dot(wo, ng)) * std::fabs(glm::dot(wi, ns)));
    vec3 want = fLocal * std::fabs(glm::dot(wi, ns)) * correction;
    ASSERT_FALSE(isBlack(want));
    EXPECT_NEAR(got.x / want.x, 1.f, 1e-5f) << kindName(kind);
    EXPECT_GT(std::fabs(correction - 1.f), 0.05f);  // the construction really has ns ≠ ng
    vec3 radiance = bsdfEvalWorld(p, hit, wo, wi, TransportMode::Radiance);
    EXPECT_NEAR(got.x / radiance.x, correction, 1e-5f);
  }
  // With ns = ng the correction is 1 and both modes agree for a reciprocal BSDF.
  SurfaceHit flat;
  flat.shading = Frame::fromNormal(flat.ng);
  BsdfParams p = whiteParams(MaterialKind::Plastic);
  vec3 wo = unit(-0.7f, 0.2f, 0.5f), wi = unit(0.6f, -0.1f, 0.4f);
  EXPECT_NEAR(bsdfEvalWorld(p, flat, wo, wi, TransportMode::Importance).x,
              bsdfEvalWorld(p, flat, wo, wi, TransportMode::Radiance).x, 1e-6f);
}

TEST(BsdfWorld, LeakRuleUsesGeometricNormal) {
  SurfaceHit hit = tiltedHit();
  const vec3 ns = hit.shading.n, ng = hit.ng;
  BsdfParams diffuse = whiteParams(MaterialKind::Diffuse);
  vec3 wo = unit(-0.3f, 0.f, 1.f);
  // Above the shading plane, below the geometric one: the diffuse BRDF would reflect it.
  vec3 under = unit(1.f, 0.f, -0.1f);
  ASSERT_GT(glm::dot(under, ns), 0.f);
  ASSERT_LT(glm::dot(under, ng), 0.f);
  ASSERT_FALSE(isBlack(bsdfEval(diffuse, hit.shading.toLocal(wo), hit.shading.toLocal(under),
                                TransportMode::Radiance)));
  for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance})
    EXPECT_TRUE(isBlack(bsdfEvalWorld(diffuse, hit, wo, under, mode)));
  EXPECT_EQ(bsdfPdfWorld(diffuse, hit, wo, under), 0.f);

  // Every pair: the world value is the local one exactly when the geometric sides agree with the
  // shading sides (both reflection or both transmission), else 0. A steeper tilt makes the
  // disagreeing wedge large enough for rough glass to produce transmissions into it.
  SurfaceHit steep;
  steep.shading = Frame::fromNormal(glm::normalize(vec3(0.8f, 0.f, 1.f)));
  Rng rng(42);
  int leaksBlocked[2] = {0, 0};
  for (MaterialKind kind : {MaterialKind::Diffuse, MaterialKind::RoughDielectric}) {
    BsdfParams p = whiteParams(kind, 0.9f);
    for (int s = 0; s < 200000; ++s) {
      vec3 a = sampleUniformSphere(vec2{rng.uniform(), rng.uniform()});
      vec3 b = sampleUniformSphere(vec2{rng.uniform(), rng.uniform()});
      if (glm::dot(a, steep.ng) * glm::dot(a, steep.shading.n) <= 0.f) continue;  // wo on one side
      vec3 local =
          bsdfEval(p, steep.shading.toLocal(a), steep.shading.toLocal(b), TransportMode::Radiance);
      vec3 world = bsdfEvalWorld(p, steep, a, b, TransportMode::Radiance);
      bool agree = (glm::dot(a, steep.ng) * glm::dot(b, steep.ng) > 0.f) ==
                   (glm::dot(a, steep.shading.n) * glm::dot(b, steep.shading.n) > 0.f);
      if (!agree) {
        ASSERT_TRUE(isBlack(world));
        ASSERT_EQ(bsdfPdfWorld(p, steep, a, b), 0.f);
        leaksBlocked[kind == MaterialKind::Diffuse ? 0 : 1] += !isBlack(local);
      } else {
        ASSERT_EQ(isBlack(world), isBlack(local));
      }
    }
  }
  EXPECT_GT(leaksBlocked[0], 100);  // diffuse reflections below the geometric plane
  EXPECT_GT(leaksBlocked[1], 100);  // glass transmissions that stay above it, or reflections below

  // wo above ng but below ns: nothing is reflected or sampled.
  vec3 woBetween = unit(-1.f, 0.f, 0.1f);
  ASSERT_LT(glm::dot(woBetween, ns), 0.f);
  ASSERT_GT(glm::dot(woBetween, ng), 0.f);
  EXPECT_TRUE(isBlack(
      bsdfEvalWorld(diffuse, hit, woBetween, unit(0.f, 0.f, 1.f), TransportMode::Radiance)));
  BsdfWorldSample ws;
  EXPECT_FALSE(
      bsdfSampleWorld(diffuse, hit, woBetween, 0.5f, vec2(0.5f), TransportMode::Radiance, &ws));
}

// Every sampled direction obeys the leak rule, and its weight and pdf are those of
// bsdfEvalWorld / bsdfPdfWorld (non-delta) or the delta lobe's f/pdf times Eq. 5.19.
TEST(BsdfWorld, SampleWeightMatchesEval) {
  SurfaceHit hit = tiltedHit();
  const vec3 ns = hit.shading.n, ng = hit.ng;
  const MaterialKind kinds[] = {MaterialKind::Diffuse,  MaterialKind::Plastic,
                                MaterialKind::MetalMix, MaterialKind::RoughDielectric,
                                MaterialKind::Mirror,   MaterialKind::SmoothDielectric};
  const vec3 wos[] = {unit(-0.7f, 0.2f, 0.5f), unit(0.9f, 0.1f, 0.2f), unit(0.3f, -0.4f, -0.8f)};
  Rng rng(41);
  int rejected = 0, accepted = 0;
  for (MaterialKind kind : kinds)
    for (vec3 wo : wos)
      for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance}) {
        BsdfParams p = whiteParams(kind, 0.7f);
        p.baseColor = vec3(0.8f, 0.6f, 0.4f);
        SCOPED_TRACE(describe(p, wo));
        for (int s = 0; s < 3000; ++s) {
          float uLobe = rng.uniform();
          vec2 u(rng.uniform(), rng.uniform());
          BsdfWorldSample ws;
          if (!bsdfSampleWorld(p, hit, wo, uLobe, u, mode, &ws)) {
            ++rejected;
            continue;
          }
          ++accepted;
          bool reflected = glm::dot(wo, ng) * glm::dot(ws.wi, ng) > 0.f;
          ASSERT_EQ(reflected, (ws.lobe & kLobeReflection) != 0);
          ASSERT_EQ(reflected, glm::dot(wo, ns) * glm::dot(ws.wi, ns) > 0.f);
          ASSERT_TRUE(isFinite(ws.weight));
          if (ws.isDelta()) {
            BsdfSample local;
            ASSERT_TRUE(bsdfSample(p, hit.shading.toLocal(wo), uLobe, u, mode, &local));
            float c = mode == TransportMode::Radiance
                          ? 1.f
                          : std::fabs(glm::dot(wo, ns)) * std::fabs(glm::dot(ws.wi, ng)) /
                                (std::fabs(glm::dot(wo, ng)) * std::fabs(glm::dot(ws.wi, ns)));
            vec3 want = local.f / local.pdf * c;
            ASSERT_NEAR(ws.weight.x, want.x, 1e-4f * want.x);
          } else {
            float pdf = bsdfPdfWorld(p, hit, wo, ws.wi);
            ASSERT_NEAR(ws.pdf, pdf, 1e-3f * pdf);
            vec3 want = bsdfEvalWorld(p, hit, wo, ws.wi, mode) / pdf;
            ASSERT_NEAR(ws.weight.x, want.x, 1e-3f * want.x + 1e-7f);
          }
        }
      }
  // The tilt makes some sampled directions cross the geometric plane the wrong way.
  EXPECT_GT(rejected, 0);
  EXPECT_GT(accepted, 50000);
}

TEST(ResolveBsdf, TextureAndParameters) {
  std::vector<Texture> textures(1);
  textures[0].width = 2;
  textures[0].height = 1;
  textures[0].texels = {vec3(0.5f, 0.25f, 1.f), vec3(1.f, 0.5f, 0.f)};
  textures[0].average = vec3(0.75f, 0.375f, 0.5f);
  Material m;
  m.kind = MaterialKind::Plastic;
  m.baseColor = vec3(0.8f, 0.8f, 0.5f);
  m.baseColorTexture.texture = 0;
  m.baseColorTexture.texCoord = 1;
  m.roughness = 0.01f;
  m.ior = 1.7f;
  m.specularFactor = 0.5f;
  m.specularColor = vec3(1.f, 0.5f, 2.f);
  // Texel centres: u = 0.25 is texel 0, u = 0.75 texel 1. uv1 is selected.
  BsdfParams p = resolveBsdf(m, textures, vec2(0.75f, 0.5f), vec2(0.25f, 0.5f));
  EXPECT_EQ(p.kind, MaterialKind::Plastic);
  EXPECT_NEAR(p.baseColor.x, 0.4f, 1e-6f);
  EXPECT_NEAR(p.baseColor.y, 0.2f, 1e-6f);
  EXPECT_NEAR(p.baseColor.z, 0.5f, 1e-6f);
  EXPECT_EQ(p.alpha, kDeltaAlpha);  // 0.01² = 1e-4 is clamped for a glossy kind
  EXPECT_EQ(p.eta, 1.7f);
  EXPECT_EQ(p.specularFactor, 0.5f);
  EXPECT_EQ(p.specularColor, m.specularColor);

  m.baseColorTexture.texCoord = 0;
  p = resolveBsdf(m, textures, vec2(0.75f, 0.5f), vec2(0.25f, 0.5f));
  EXPECT_NEAR(p.baseColor.x, 0.8f, 1e-6f);

  m.baseColorTexture.texture = -1;
  m.kind = MaterialKind::SmoothDielectric;
  m.roughness = 0.02f;
  m.metallic = 1.5f;
  p = resolveBsdf(m, textures, vec2(0.f), vec2(0.f));
  EXPECT_EQ(p.baseColor, m.baseColor);
  EXPECT_NEAR(p.alpha, 4e-4f, 1e-9f);  // a delta kind keeps roughness² unclamped
  EXPECT_EQ(p.metallic, 1.f);

  m.baseColorTexture.texture = 3;  // out of range: ignored rather than read out of bounds
  m.kind = MaterialKind::Conductor;
  m.roughness = 0.5f;
  p = resolveBsdf(m, textures, vec2(0.f), vec2(0.f));
  EXPECT_EQ(p.baseColor, m.baseColor);
  EXPECT_EQ(p.alpha, 0.25f);
}

// glTF: base colour = factor × texture × COLOR_0; metallic and roughness × the B and G channels
// of the metallic-roughness texture; KHR_texture_transform maps uv before the lookup.
TEST(ResolveBsdf, VertexColourMetallicRoughnessTextureAndTransform) {
  std::vector<Texture> textures(1);
  textures[0].width = 2;
  textures[0].height = 1;
  // Texel 0 (u = 0.25): metallic 0.25, roughness 0.5; texel 1 (u = 0.75): metallic 1, roughness 1.
  textures[0].texels = {vec3(0.f, 0.5f, 0.25f), vec3(0.f, 1.f, 1.f)};
  Material m;
  m.kind = MaterialKind::MetalMix;
  m.baseColor = vec3(0.5f);
  m.metallic = 1.f;
  m.roughness = 0.8f;
  m.metallicRoughnessTexture.texture = 0;
  BsdfParams p = resolveBsdf(m, textures, vec2(0.25f, 0.5f), vec2(0.f), vec3(1.f, 0.5f, 0.f));
  EXPECT_NEAR(p.baseColor.x, 0.5f, 1e-6f);
  EXPECT_NEAR(p.baseColor.y, 0.25f, 1e-6f);
  EXPECT_NEAR(p.baseColor.z, 0.f, 1e-6f);
  EXPECT_NEAR(p.metallic, 0.25f, 1e-6f);
  EXPECT_NEAR(p.alpha, 0.4f * 0.4f, 1e-6f);
  // Offset (0.5, 0), scale 1, rotation 0 moves u = 0.25 to texel 1.
  m.metallicRoughnessTexture.transformed = true;
  m.metallicRoughnessTexture.offset = vec2(0.5f, 0.f);
  p = resolveBsdf(m, textures, vec2(0.25f, 0.5f), vec2(0.f));
  EXPECT_NEAR(p.metallic, 1.f, 1e-6f);
  EXPECT_NEAR(p.alpha, 0.8f * 0.8f, 1e-6f);
}

// The transform as KHR_texture_transform defines it: uv' = T·R·S·uv, R = [cos r, sin r; −sin r,
// cos r]: with scale (2, 3), R·S·(1, 0) = (2 cos r,
// −2 sin r) and R·S·(0, 1) = (3 sin r, 3 cos r), then the offset.
TEST(TextureSlot, AppliesOffsetRotationAndScaleInTheExtensionsOrder) {
  TextureSlot slot;
  const float r = 0.5f;
  slot.row0 = vec2(std::cos(r) * 2.f, std::sin(r) * 3.f);
  slot.row1 = vec2(-std::sin(r) * 2.f, std::cos(r) * 3.f);
  slot.offset = vec2(0.1f, 0.2f);
  slot.transformed = true;
  const vec2 a = slot.uv(vec2(1.f, 0.f), vec2(9.f));
  EXPECT_NEAR(a.x, 0.1f + 2.f * std::cos(r), 1e-6f);
  EXPECT_NEAR(a.y, 0.2f - 2.f * std::sin(r), 1e-6f);
  slot.texCoord = 1;
  const vec2 b = slot.uv(vec2(9.f), vec2(0.f, 1.f));
  EXPECT_NEAR(b.x, 0.1f + 3.f * std::sin(r), 1e-6f);
  EXPECT_NEAR(b.y, 0.2f + 3.f * std::cos(r), 1e-6f);
}

}  // namespace
}  // namespace quartet::testing

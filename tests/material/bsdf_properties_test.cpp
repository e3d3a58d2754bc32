// Properties every BSDF must have: the sampler agrees with eval and pdf, energy is conserved
// (white furnace), reciprocity (generalised for refraction), the adjoint rule between transport
// modes, and finite non-negative values for any input.
//
// Monte Carlo checks use fixed seeds and a margin of 4 standard errors estimated from the samples
// themselves (a false failure has probability ~3e-5 per one-sided check).
#include <gtest/gtest.h>

#include <vector>

#include "bsdf_test_util.h"
#include "material/fresnel.h"
#include "material/specular_albedo.h"
#include "sampling/rng.h"
#include "sampling/warp.h"

namespace quartet::testing {
namespace {

constexpr MaterialKind kGlossyKinds[] = {MaterialKind::Diffuse, MaterialKind::Plastic,
                                         MaterialKind::Conductor, MaterialKind::MetalMix,
                                         MaterialKind::RoughDielectric};

float relativeError(vec3 a, vec3 b) {
  float scale = glm::max(maxComponent(glm::abs(a)), maxComponent(glm::abs(b)));
  return scale > 0.f ? maxComponent(glm::abs(a - b)) / scale : 0.f;
}

vec3 randomUnit(Rng& rng) {
  return sampleUniformSphere(vec2{rng.uniform(), rng.uniform()});
}

// ---------------------------------------------------------------------------------------------
// Sample vs eval/pdf.

TEST(BsdfConsistency, SampleMatchesEvalAndPdf) {
  const float roughnesses[] = {0.05f, 0.3f, 0.8f};
  const float thetas[] = {0.f, 40.f, 80.f, 89.f, 120.f, 170.f};
  int checked = 0;
  for (MaterialKind kind : kGlossyKinds)
    for (float r : roughnesses)
      for (float t : thetas)
        for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance}) {
          BsdfParams p = whiteParams(kind, r);
          p.baseColor = vec3(0.9f, 0.6f, 0.2f);
          vec3 wo = directionAtDegrees(t);
          SCOPED_TRACE(describe(p, wo));
          Rng rng(hashIndices(1, checked));
          for (int s = 0; s < 2000; ++s) {
            BsdfSample bs;
            float uLobe = rng.uniform();
            vec2 u(rng.uniform(), rng.uniform());
            if (!bsdfSample(p, wo, uLobe, u, mode, &bs)) continue;
            ASSERT_FALSE(bs.isDelta());
            ASSERT_EQ(bs.lobe & ~bsdfLobes(p), 0);
            ASSERT_NEAR(glm::length(bs.wi), 1.f, 1e-4f);
            bool reflected = bs.wi.z * wo.z > 0.f;
            ASSERT_EQ(reflected, (bs.lobe & kLobeReflection) != 0);
            ASSERT_EQ(reflected ? 1.f : (wo.z > 0.f ? p.eta : 1.f / p.eta), bs.etaRel);
            float pdf = bsdfPdf(p, wo, bs.wi);
            ASSERT_NEAR(bs.pdf, pdf, 1e-3f * pdf);
            ASSERT_LE(relativeError(bs.f, bsdfEval(p, wo, bs.wi, mode)), 1e-3f);
          }
          ++checked;
        }
  EXPECT_EQ(checked, 5 * 3 * 6 * 2);
}

TEST(BsdfConsistency, DeltaLobes) {
  Rng rng(3);
  for (int s = 0; s < 2000; ++s) {
    vec3 wo = randomUnit(rng);
    if (std::fabs(wo.z) < 1e-3f) continue;
    for (MaterialKind kind : {MaterialKind::Mirror, MaterialKind::SmoothDielectric}) {
      BsdfParams p = whiteParams(kind);
      p.baseColor = vec3(0.8f, 0.5f, 0.3f);
      ASSERT_TRUE(bsdfIsDeltaOnly(p));
      vec3 other = randomUnit(rng);
      EXPECT_TRUE(isBlack(bsdfEval(p, wo, other, TransportMode::Radiance)));
      EXPECT_EQ(bsdfPdf(p, wo, other), 0.f);
      BsdfSample bs;
      ASSERT_TRUE(bsdfSample(p, wo, rng.uniform(), vec2(0.5f), TransportMode::Radiance, &bs));
      ASSERT_TRUE(bs.isDelta());
      ASSERT_EQ(bs.lobe & ~bsdfLobes(p), 0);
      if (bs.lobe & kLobeReflection) {
        EXPECT_NEAR(glm::length(bs.wi - vec3(-wo.x, -wo.y, wo.z)), 0.f, 1e-5f);
        EXPECT_EQ(bs.etaRel, 1.f);
      } else {
        // Snell: η_o sin θo = η_i sin θi, tangential components opposite, etaRel = η_i/η_o.
        float etaO = wo.z > 0.f ? 1.f : p.eta, etaI = wo.z > 0.f ? p.eta : 1.f;
        EXPECT_LT(bs.wi.z * wo.z, 0.f);
        EXPECT_NEAR(etaO * wo.x, -etaI * bs.wi.x, 1e-5f);
        EXPECT_NEAR(etaO * wo.y, -etaI * bs.wi.y, 1e-5f);
        EXPECT_FLOAT_EQ(bs.etaRel, etaI / etaO);
      }
      if (kind == MaterialKind::Mirror) {
        EXPECT_LE(relativeError(bs.f / bs.pdf, fresnelSchlick(p.baseColor, std::fabs(wo.z))),
                  1e-6f);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Energy: the white furnace ∫ f |cos θi| dωi for baseColor = 1, estimated with each kind's own
// sampler (f|cos|/pdf, or f/pdf for delta lobes; failed samples count 0). Importance mode: the
// flux form, which is ≤ 1 for refraction too (Radiance mode carries 1/η_rel²).

MeanEstimate furnace(const BsdfParams& p, vec3 wo, TransportMode mode, int n, uint64_t seed) {
  MeanEstimate m;
  Rng rng(seed);
  for (int s = 0; s < n; ++s) {
    BsdfSample bs;
    float uLobe = rng.uniform();
    vec2 u(rng.uniform(), rng.uniform());
    double w = 0;
    if (bsdfSample(p, wo, uLobe, u, mode, &bs))
      w = bs.isDelta() ? bs.f.x / bs.pdf : bs.f.x * std::fabs(bs.wi.z) / bs.pdf;
    m.add(w);
  }
  return m;
}

TEST(BsdfEnergy, WhiteFurnaceAtMostOne) {
  const float roughnesses[] = {0.05f, 0.2f, 0.5f, 0.8f, 1.f};
  const float thetas[] = {0.f, 30.f, 60.f, 80.f, 89.f, 100.f, 150.f};
  constexpr int kN = 40000;
  int config = 0;
  for (MaterialKind kind : kGlossyKinds)
    for (float r : roughnesses)
      for (float t : thetas) {
        BsdfParams p = whiteParams(kind, r);
        vec3 wo = directionAtDegrees(t);
        MeanEstimate m = furnace(p, wo, TransportMode::Importance, kN, hashIndices(2, config++));
        SCOPED_TRACE(describe(p, wo));
        EXPECT_LE(m.mean() - 4.0 * m.stdErr(), 1.0) << m.mean() << " ± " << m.stdErr();
        float mu = std::fabs(wo.z);
        SpecularAlbedo table = specularAlbedo(mu, p.alpha);
        switch (kind) {
          case MaterialKind::Diffuse:
            // Cosine sampling makes every weight exactly 1.
            EXPECT_NEAR(m.mean(), 1.0, 1e-5);
            break;
          case MaterialKind::Plastic:
            // The Kelemen coupling gives E + (1 − E_table) ≥ 1 − (table bias ≤ 0.004).
            EXPECT_GE(m.mean() + 4.0 * m.stdErr(), 0.995) << m.mean();
            break;
          case MaterialKind::Conductor:
            // F = 1: the albedo is the tabulated A(μ, α), an independent quadrature.
            EXPECT_NEAR(m.mean(), table.a, 4.0 * m.stdErr() + 0.005);
            break;
          case MaterialKind::MetalMix: {
            double expected = 0.5 * table.a + 0.5;  // half conductor, half white plastic (≈1)
            EXPECT_NEAR(m.mean(), expected, 4.0 * m.stdErr() + 0.005);
            break;
          }
          case MaterialKind::RoughDielectric:
            // Single scattering loses little for a narrow lobe away from grazing angles.
            if (r <= 0.2f && (t <= 60.f || t >= 150.f)) {
              EXPECT_GE(m.mean(), 0.95);
            }
            break;
          default:
            break;
        }
      }
}

// Lambert against an estimator that does not use its sampler: uniform directions over the
// sphere, weight f |cos| · 4π. Equals 1 within 4σ.
TEST(BsdfEnergy, LambertAlbedoIsOneUnderUniformSampling) {
  BsdfParams p = whiteParams(MaterialKind::Diffuse);
  for (float t : {0.f, 45.f, 85.f}) {
    vec3 wo = directionAtDegrees(t);
    MeanEstimate m;
    Rng rng(11);
    for (int s = 0; s < 200000; ++s) {
      vec3 wi = randomUnit(rng);
      m.add(bsdfEval(p, wo, wi, TransportMode::Radiance).x * std::fabs(wi.z) / uniformSpherePdf());
    }
    EXPECT_NEAR(m.mean(), 1.0, 4.0 * m.stdErr()) << t;
  }
}

// The smooth dielectric's two delta lobes carry F and 1 − F: in Importance mode the expected
// weight Σ P(lobe) · weight(lobe) is exactly 1, in Radiance mode F + (1 − F)/η_rel².
TEST(BsdfEnergy, SmoothDielectricWeightsSumToOne) {
  BsdfParams p = whiteParams(MaterialKind::SmoothDielectric);
  for (float t : {0.f, 20.f, 41.f, 42.f, 60.f, 89.f, 120.f, 139.f, 170.f}) {
    vec3 wo = directionAtDegrees(t);
    float eta = wo.z > 0.f ? p.eta : 1.f / p.eta;
    float fr = fresnelDielectric(std::fabs(wo.z), eta);
    for (TransportMode mode : {TransportMode::Importance, TransportMode::Radiance}) {
      BsdfSample refl, refr;
      ASSERT_TRUE(bsdfSample(p, wo, 0.5f * fr, vec2(0.5f), mode, &refl));
      ASSERT_TRUE(refl.lobe & kLobeReflection);
      double expected = refl.pdf * (refl.f.x / refl.pdf);
      bool tir = fr >= 1.f;
      if (!tir) {
        ASSERT_TRUE(bsdfSample(p, wo, fr + 0.5f * (1.f - fr), vec2(0.5f), mode, &refr));
        ASSERT_TRUE(refr.lobe & kLobeTransmission);
        EXPECT_NEAR(refl.pdf + refr.pdf, 1.f, 1e-6f);
        expected += refr.pdf * (refr.f.x / refr.pdf);
      }
      double want = mode == TransportMode::Importance || tir ? 1.0 : fr + (1.0 - fr) / (eta * eta);
      EXPECT_NEAR(expected, want, 1e-5) << t;
    }
  }
}

TEST(BsdfEnergy, MirrorWeightIsSchlick) {
  BsdfParams p = whiteParams(MaterialKind::Mirror);
  p.baseColor = vec3(0.9f, 0.5f, 0.1f);
  for (float t : {0.f, 60.f, 89.f, 135.f}) {
    vec3 wo = directionAtDegrees(t);
    BsdfSample bs;
    ASSERT_TRUE(bsdfSample(p, wo, 0.3f, vec2(0.5f), TransportMode::Radiance, &bs));
    EXPECT_LE(relativeError(bs.f / bs.pdf, fresnelSchlick(p.baseColor, std::fabs(wo.z))), 1e-6f);
  }
}

// specularFactor = 0 switches the layer off: Plastic becomes Lambert exactly.
TEST(BsdfEnergy, PlasticWithoutSpecularIsLambert) {
  BsdfParams plastic = whiteParams(MaterialKind::Plastic, 0.4f);
  plastic.baseColor = vec3(0.7f, 0.4f, 0.2f);
  plastic.specularFactor = 0.f;
  BsdfParams lambert = plastic;
  lambert.kind = MaterialKind::Diffuse;
  Rng rng(5);
  for (int s = 0; s < 1000; ++s) {
    vec3 wo = randomUnit(rng), wi = randomUnit(rng);
    EXPECT_LE(relativeError(bsdfEval(plastic, wo, wi, TransportMode::Radiance),
                            bsdfEval(lambert, wo, wi, TransportMode::Radiance)),
              1e-6f);
    EXPECT_NEAR(bsdfPdf(plastic, wo, wi), bsdfPdf(lambert, wo, wi), 1e-6f);
  }
}

// ---------------------------------------------------------------------------------------------
// Reciprocity.

TEST(BsdfReciprocity, ReflectionKindsAreSymmetric) {
  Rng rng(21);
  int nonzero = 0;
  for (int s = 0; s < 20000; ++s) {
    MaterialKind kind = kGlossyKinds[s % 4];  // the opaque ones
    BsdfParams p = whiteParams(kind, 0.1f + 0.9f * rng.uniform());
    p.baseColor = vec3(rng.uniform(), rng.uniform(), rng.uniform());
    p.specularColor = vec3(rng.uniform(), rng.uniform(), rng.uniform()) * 1.5f;
    p.eta = 1.f + 2.f * rng.uniform();
    p.metallic = rng.uniform();
    vec3 wo = randomUnit(rng), wi = randomUnit(rng);
    vec3 a = bsdfEval(p, wo, wi, TransportMode::Radiance);
    vec3 b = bsdfEval(p, wi, wo, TransportMode::Radiance);
    ASSERT_LE(relativeError(a, b), 1e-3f) << describe(p, wo);
    nonzero += !isBlack(a);
  }
  EXPECT_GT(nonzero, 5000);
}

// With η(w) the index on w's side: Radiance mode f(wo,wi)/η(wo)² = f(wi,wo)/η(wi)² (Veach 1997
// Eq. 5.14, there written f(ωi→ωo)/η_o² = f(ωo→ωi)/η_i² with light flowing from ωi), and
// Importance mode f*(wo,wi) = f(wi,wo) (the adjoint, §5.2).
TEST(BsdfReciprocity, RoughDielectricGeneralised) {
  Rng rng(22);
  int transmissions = 0;
  for (int s = 0; s < 20000; ++s) {
    BsdfParams p = whiteParams(MaterialKind::RoughDielectric, 0.1f + 0.9f * rng.uniform());
    p.baseColor = vec3(rng.uniform(), rng.uniform(), rng.uniform());
    p.eta = 1.2f + rng.uniform();
    vec3 wo = randomUnit(rng), wi = randomUnit(rng);
    auto eta = [&](vec3 w) { return w.z > 0.f ? 1.f : p.eta; };
    vec3 radOI = bsdfEval(p, wo, wi, TransportMode::Radiance);
    vec3 radIO = bsdfEval(p, wi, wo, TransportMode::Radiance);
    vec3 impOI = bsdfEval(p, wo, wi, TransportMode::Importance);
    SCOPED_TRACE(describe(p, wo));
    // Near total internal reflection 1 − F and the half vector are ill-conditioned in float; the
    // absolute floor covers those values, which are ~1e-8 where typical ones are ≥ 1e-2. A grazing
    // direction outside refracts to near the critical angle inside, where the exact Fresnel term
    // has an unbounded derivative: float rounding of the cosines alone moves it by ~1e-3 there
    // (seen: 1.6e-3 at |wo.z| = 0.048), so grazing pairs get 1e-2.
    const bool grazing = std::fabs(wo.z) < 0.1f || std::fabs(wi.z) < 0.1f;
    auto close = [grazing](vec3 a, vec3 b) {
      return maxComponent(glm::abs(a - b)) <=
             (grazing ? 1e-2f : 1e-3f) * maxComponent(glm::max(a, b)) + 1e-5f;
    };
    ASSERT_TRUE(close(radOI / sqr(eta(wo)), radIO / sqr(eta(wi))));
    ASSERT_TRUE(close(impOI, radIO))
        << "imp(wo,wi) " << impOI.x << " " << impOI.y << " " << impOI.z << " rad(wi,wo) " << radIO.x
        << " " << radIO.y << " " << radIO.z << " wi " << wi.x << " " << wi.y << " " << wi.z;
    if (wo.z * wi.z < 0.f && !isBlack(radOI)) ++transmissions;
  }
  EXPECT_GT(transmissions, 2000);
}

// ---------------------------------------------------------------------------------------------
// Fuzz: any unit directions (grazing, exactly in the plane, from below) and any parameters in or
// at the edge of their ranges give finite, non-negative values.

TEST(BsdfFuzz, FiniteAndNonNegative) {
  Rng rng(31);
  const float alphas[] = {0.f, 1e-6f, kDeltaAlpha, 0.01f, 0.5f, 1.f, 2.f};
  const float etas[] = {0.f, 1.f, 1.0001f, 1.33f, 1.5f, 2.4f, 1e3f, kInfinity};
  const float zs[] = {0.f, 1e-9f, -1e-9f, 1e-6f, -1e-6f, 1e-3f, 1.f, -1.f};
  auto direction = [&]() {
    vec3 w = randomUnit(rng);
    if (rng.uniform() < 0.3f) {
      float z = zs[rng.nextU32() % 8];
      float s = safeSqrt(1.f - z * z), phi = 2.f * kPi * rng.uniform();
      w = vec3(s * std::cos(phi), s * std::sin(phi), z);
    }
    return w;
  };
  auto ok = [](vec3 v) { return isFinite(v) && v.x >= 0.f && v.y >= 0.f && v.z >= 0.f; };
  for (int s = 0; s < 300000; ++s) {
    BsdfParams p;
    p.kind = static_cast<MaterialKind>(rng.nextU32() % 7);
    p.baseColor = vec3(rng.uniform(), rng.uniform(), rng.uniform());
    p.metallic = rng.uniform();
    p.alpha = rng.uniform() < 0.5f ? alphas[rng.nextU32() % 7] : rng.uniform();
    p.eta = rng.uniform() < 0.5f ? etas[rng.nextU32() % 8] : 1.f + 2.f * rng.uniform();
    p.specularFactor = rng.uniform() < 0.2f ? 0.f : rng.uniform();
    p.specularColor = 2.f * vec3(rng.uniform(), rng.uniform(), rng.uniform());
    vec3 wo = direction(), wi = direction();
    TransportMode mode = (s & 1) ? TransportMode::Radiance : TransportMode::Importance;
    SCOPED_TRACE(describe(p, wo));
    vec3 f = bsdfEval(p, wo, wi, mode);
    float pdf = bsdfPdf(p, wo, wi);
    ASSERT_TRUE(ok(f)) << f.x << " " << f.y << " " << f.z;
    ASSERT_TRUE(std::isfinite(pdf) && pdf >= 0.f) << pdf;
    BsdfSample bs;
    float uLobe = rng.uniform() < 0.1f ? 0x1.fffffep-1f : rng.uniform();
    vec2 u(rng.uniform(), rng.uniform());
    if (rng.uniform() < 0.1f) u = vec2(0.f, 0x1.fffffep-1f);
    if (bsdfSample(p, wo, uLobe, u, mode, &bs)) {
      ASSERT_TRUE(isFinite(bs.wi));
      ASSERT_NEAR(glm::length(bs.wi), 1.f, 1e-3f);
      ASSERT_TRUE(ok(bs.f));
      ASSERT_TRUE(std::isfinite(bs.pdf) && bs.pdf > 0.f) << bs.pdf;
      ASSERT_TRUE(std::isfinite(bs.etaRel) && bs.etaRel > 0.f);
    }
  }
}

}  // namespace
}  // namespace quartet::testing

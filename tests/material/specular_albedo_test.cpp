// The tabulated specular-layer albedo behind Plastic's diffuse coupling (specular_albedo.h): an
// upper bound of fresh quadrature (so the coupling cannot create energy), close to it (so it
// does not lose much), and averages consistent with the interpolant.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "material/material.h"
#include "material/microfacet.h"
#include "material/specular_albedo.h"
#include "sampling/rng.h"

namespace quartet {
namespace {

TEST(SpecularAlbedoTable, BoundsQuadratureFromAbove) {
  Rng rng(51);
  double worstBelow = 0, worstAbove = 0;
  for (int k = 0; k < 48; ++k) {
    // Half the points log-uniform, to reach grazing angles and narrow lobes.
    float mu = (k % 2) ? rng.uniform() : std::exp(std::log(kMinCosTheta) * rng.uniform());
    float alpha = (k % 3) ? rng.uniform() : std::exp(std::log(kDeltaAlpha) * rng.uniform());
    mu = glm::max(mu, kMinCosTheta);
    alpha = glm::max(alpha, kDeltaAlpha);
    SpecularAlbedo quad = integrateSpecularAlbedo(mu, alpha, 160);
    SpecularAlbedo tab = specularAlbedo(mu, alpha);
    for (double d : {tab.a - quad.a, tab.b - quad.b}) {
      worstBelow = std::min(worstBelow, d);
      worstAbove = std::max(worstAbove, d);
    }
  }
  // Below: only quadrature noise between this 160² rule and the generator's (≈1e-4).
  EXPECT_GE(worstBelow, -3e-4);
  EXPECT_LE(worstAbove, 6e-3);
}

TEST(SpecularAlbedoTable, KnownLimits) {
  // A very narrow lobe at normal incidence loses nothing to masking, and (1 − wo·h)^5 ≈ 0.
  SpecularAlbedo e = specularAlbedo(1.f, kDeltaAlpha);
  EXPECT_NEAR(e.a, 1.0, 1e-3);
  EXPECT_NEAR(e.b, 0.0, 1e-3);
  // Narrow lobe at 60°: B is the Schlick weight of the macro angle, (1 − 0.5)^5.
  e = specularAlbedo(0.5f, kDeltaAlpha);
  EXPECT_NEAR(e.b, 1.0 / 32.0, 2e-3);
  // Rough lobes lose energy to single scattering: A < 1 and decreasing with α.
  EXPECT_LT(specularAlbedo(0.5f, 1.f).a, specularAlbedo(0.5f, 0.25f).a);
  EXPECT_LT(specularAlbedo(0.5f, 1.f).a, 0.8f);
}

// Ē(α) = 2∫ E(μ) μ dμ of the very function the lookup returns (Simpson, fine steps in √μ).
TEST(SpecularAlbedoTable, AveragesMatchInterpolant) {
  for (float alpha : {kDeltaAlpha, 0.003f, 0.02f, 0.1f, 0.37f, 0.8f, 1.f}) {
    constexpr int n = 20000;
    double sa = 0, sb = 0;
    for (int k = 0; k <= n; ++k) {
      double s = static_cast<double>(k) / n, mu = s * s;  // dμ = 2s ds
      double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      SpecularAlbedo e = specularAlbedo(static_cast<float>(mu), alpha);
      sa += w * e.a * mu * 2 * s;
      sb += w * e.b * mu * 2 * s;
    }
    SpecularAlbedo avg = specularAlbedoAverage(alpha);
    EXPECT_NEAR(avg.a, 2 * sa / (3.0 * n), 2e-4) << alpha;
    EXPECT_NEAR(avg.b, 2 * sb / (3.0 * n), 2e-4) << alpha;
  }
}

// Regenerates specular_albedo_table.h's arrays (about a minute on 2 cores) when
// QUARTET_PRINT_SPECULAR_ALBEDO_TABLE is set; skipped otherwise.
TEST(SpecularAlbedoTable, Regenerate) {
  if (!std::getenv("QUARTET_PRINT_SPECULAR_ALBEDO_TABLE"))
    GTEST_SKIP() << "set QUARTET_PRINT_SPECULAR_ALBEDO_TABLE=1";
  SpecularAlbedoTableData d = buildSpecularAlbedoTable(384, 128, 3);
  const int n = kSpecularAlbedoTableSize;
  std::printf(
      "inline constexpr float "
      "kSpecularAlbedoTable[kSpecularAlbedoTableSize][kSpecularAlbedoTableSize][2] = {\n");
  for (int r = 0; r < n; ++r) {
    std::printf("    {");
    for (int i = 0; i < n; ++i)
      std::printf("{%.7gf, %.7gf}%s", d.values[(r * n + i) * 2], d.values[(r * n + i) * 2 + 1],
                  i + 1 < n ? ", " : "");
    std::printf("},\n");
  }
  std::printf(
      "};\n\ninline constexpr float kSpecularAlbedoAverage[kSpecularAlbedoTableSize][2] = {\n");
  for (int r = 0; r < n; ++r)
    std::printf("    {%.7gf, %.7gf},\n", d.averages[r * 2], d.averages[r * 2 + 1]);
  std::printf("};\n");
}

}  // namespace
}  // namespace quartet

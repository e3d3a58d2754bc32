#include "material/specular_albedo.h"

#include <algorithm>
#include <thread>

#include "material/fresnel.h"
#include "material/microfacet.h"

namespace quartet {
namespace {

constexpr int kN = kSpecularAlbedoTableSize;

double invertCoord(double s, double xMin, double logWeight) {
  double lo = xMin, hi = 1.0;
  for (int k = 0; k < 100; ++k) {
    double mid = 0.5 * (lo + hi);
    (specularAlbedoCoord(mid, xMin, logWeight) < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Runs body(k) for k in [0, count) on all hardware threads.
template <typename Body>
void parallelFor(int count, const Body& body) {
  int threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int k = t; k < count; k += threads) body(k);
    });
  for (auto& th : pool) th.join();
}

}  // namespace

double specularAlbedoNodeMu(int i) {
  return invertCoord(static_cast<double>(i) / (kN - 1), kAlbedoMuMin, kAlbedoMuLogWeight);
}

double specularAlbedoNodeAlpha(int r) {
  return invertCoord(static_cast<double>(r) / (kN - 1), kAlbedoAlphaMin, kAlbedoAlphaLogWeight);
}

SpecularAlbedo integrateSpecularAlbedo(float mu, float alpha, int n) {
  mu = glm::clamp(mu, kMinCosTheta, 1.f);
  vec3 wo(safeSqrt(1.f - mu * mu), 0.f, mu);
  float g1 = ggxG1(wo, alpha);
  double sumA = 0.0, sumB = 0.0;
  for (int i = 0; i < n; ++i) {
    // u.x = 1 − (1 − v)⁴ crowds nodes towards u.x = 1, the tail of steep microfacets whose
    // reflections cross the horizon; with uniform u.x, narrow lobes are off by ~α².
    double v = (i + 0.5) / n;
    double jacobian = 4.0 * (1.0 - v) * (1.0 - v) * (1.0 - v);
    float ux = static_cast<float>(1.0 - (1.0 - v) * (1.0 - v) * (1.0 - v) * (1.0 - v));
    for (int j = 0; j < n; ++j) {
      vec3 m = sampleGgxVisibleNormal(wo, alpha, vec2(ux, (j + 0.5f) / n));
      vec3 wi = reflectAbout(wo, m);
      if (wi.z <= 0.f) continue;
      // f·cos/pdf for pdf = D_wo(m)/(4 wo·m) is G2/G1(wo) (Heitz 2018 Eq. 17 with Eq. 1).
      double w = jacobian * ggxG2(wo, wi, alpha) / g1;
      sumA += w;
      sumB += w * schlickWeight(glm::dot(wo, m));
    }
  }
  double inv = 1.0 / (static_cast<double>(n) * n);
  return {static_cast<float>(sumA * inv), static_cast<float>(sumB * inv)};
}

SpecularAlbedoTableData buildSpecularAlbedoTable(int nodeQuadrature, int checkQuadrature,
                                                 int checksPerAxis) {
  std::vector<double> table(kN * kN * 2);
  auto at = [&](int r, int i, int c) -> double& { return table[(r * kN + i) * 2 + c]; };
  parallelFor(kN * kN, [&](int k) {
    int r = k / kN, i = k % kN;
    SpecularAlbedo e =
        integrateSpecularAlbedo(static_cast<float>(specularAlbedoNodeMu(i)),
                                static_cast<float>(specularAlbedoNodeAlpha(r)), nodeQuadrature);
    at(r, i, 0) = e.a;
    at(r, i, 1) = e.b;
  });

  // Quadrature at interior points of every cell, then raise the cell's corners by any deficit.
  // Raising a corner only increases interpolants, so one pass leaves every point bounded.
  int cells = (kN - 1) * (kN - 1), per = checksPerAxis * checksPerAxis;
  std::vector<SpecularAlbedo> truth(static_cast<size_t>(cells) * per);
  auto checkPoint = [&](int cell, int q, double* su, double* sr) {
    int r = cell / (kN - 1), i = cell % (kN - 1);
    *su = (i + (q % checksPerAxis + 0.5) / checksPerAxis) / (kN - 1);
    *sr = (r + (q / checksPerAxis + 0.5) / checksPerAxis) / (kN - 1);
  };
  parallelFor(cells * per, [&](int k) {
    double su, sr;
    checkPoint(k / per, k % per, &su, &sr);
    truth[k] = integrateSpecularAlbedo(
        static_cast<float>(invertCoord(su, kAlbedoMuMin, kAlbedoMuLogWeight)),
        static_cast<float>(invertCoord(sr, kAlbedoAlphaMin, kAlbedoAlphaLogWeight)),
        checkQuadrature);
  });
  constexpr double kMargin = 2e-5;  // covers float rounding in the renderer's lookup
  for (int k = 0; k < cells * per; ++k) {
    int cell = k / per, r = cell / (kN - 1), i = cell % (kN - 1);
    double su, sr;
    checkPoint(cell, k % per, &su, &sr);
    double tu = su * (kN - 1) - i, tr = sr * (kN - 1) - r;
    for (int c = 0; c < 2; ++c) {
      double interp = (1 - tr) * ((1 - tu) * at(r, i, c) + tu * at(r, i + 1, c)) +
                      tr * ((1 - tu) * at(r + 1, i, c) + tu * at(r + 1, i + 1, c));
      double target = c == 0 ? truth[k].a : truth[k].b;
      double deficit = target + kMargin - interp;
      if (deficit > 0)
        for (int dr = 0; dr < 2; ++dr)
          for (int di = 0; di < 2; ++di) at(r + dr, i + di, c) += deficit;
    }
  }
  for (double& v : table) v = std::min(v, 1.0);  // true albedos are ≤ 1, so the cap keeps bounds

  // Ē per row: 2∫ E μ dμ of the interpolant, composite Simpson per segment in μ.
  SpecularAlbedoTableData out;
  out.values.assign(table.begin(), table.end());
  out.averages.resize(kN * 2);
  constexpr int kSteps = 64;
  for (int r = 0; r < kN; ++r) {
    for (int c = 0; c < 2; ++c) {
      double sum = 0.0;
      for (int i = 0; i + 1 < kN; ++i) {
        double m0 = i == 0 ? 0.0 : specularAlbedoNodeMu(i), m1 = specularAlbedoNodeMu(i + 1);
        double h = (m1 - m0) / kSteps;
        for (int k = 0; k <= kSteps; ++k) {
          double mu = m0 + k * h;
          double s = specularAlbedoCoord(mu, double(kAlbedoMuMin), double(kAlbedoMuLogWeight));
          double t = glm::clamp(s * (kN - 1) - i, 0.0, 1.0);
          double e = (1 - t) * at(r, i, c) + t * at(r, i + 1, c);
          double w = (k == 0 || k == kSteps) ? 1.0 : (k % 2 ? 4.0 : 2.0);
          sum += w * e * mu * h / 3.0;
        }
      }
      out.averages[r * 2 + c] = static_cast<float>(2.0 * sum);
    }
  }
  return out;
}

}  // namespace quartet

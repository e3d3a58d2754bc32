// Pearson chi-square goodness of fit of every non-delta sampler against its own pdf.
//
// The sphere is cut into bins uniform in (cos θ', φ') of a binning frame whose pole is the
// local x axis: the normal-incidence peaks (±z) then sit in regular equatorial bins instead of
// where all φ bins meet, and the horizon z = 0, where many pdfs jump, is the bin edge φ' ∈ {0, π}.
// The expected count of a bin is N ∫ pdf over it (Simpson on a fine grid, adaptive where
// needed), and the sampler's failures form one more bin expecting N (1 − ∫ pdf). Bins expecting
// fewer than 5 samples are pooled. Each configuration is rejected at 1 % / (number of
// configurations) (Bonferroni), so the whole suite falsely fails with probability ≤ 1 %; seeds are
// fixed, so it is deterministic. Narrow lobes (α = 0.04) span only a few bins: for them the test
// checks the lobe's mass and coarse shape, the wide ones (α = 0.81) their full shape.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bsdf_test_util.h"
#include "sampling/rng.h"

namespace quartet::testing {
namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr int kCosBins = 32;
constexpr int kPhiBins = 64;
constexpr int kSamples = 500'000;
constexpr double kMinExpected = 5.0;
constexpr double kSignificance = 0.01;

// Regularised upper incomplete gamma Q(a, x): power series for x < a + 1, else the continued
// fraction by the modified Lentz method (Numerical Recipes 3rd ed. §6.2).
double gammaQ(double a, double x) {
  if (x <= 0.0) return 1.0;
  double lnPrefix = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000 && std::fabs(term) > std::fabs(sum) * 1e-15; ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return 1.0 - sum * std::exp(lnPrefix);
  }
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < 1e-15) break;
  }
  return std::exp(lnPrefix) * h;
}

// Binning frame: cos θ' = w.x, φ' = atan2(w.z, w.y).
vec3 binDirection(double cosTheta, double phi) {
  double s = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
  return vec3(static_cast<float>(cosTheta), static_cast<float>(s * std::cos(phi)),
              static_cast<float>(s * std::sin(phi)));
}

int binIndex(vec3 w) {
  float c = glm::clamp(w.x, -1.f, 1.f);
  int ic = glm::min(static_cast<int>((c + 1.f) * 0.5f * kCosBins), kCosBins - 1);
  float phi = std::atan2(w.z, w.y);
  if (phi < 0.f) phi += 2.f * kPi;
  int ip = glm::min(static_cast<int>(phi / (2.f * kPi) * kPhiBins), kPhiBins - 1);
  return ic * kPhiBins + ip;
}

// Simpson's rule on a (θ', φ') rectangle from its 3×3 nodes.
template <typename F>
double simpson(const F& f, double t0, double t1, double p0, double p1) {
  constexpr double w[3] = {1, 4, 1};
  double sum = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      sum += w[i] * w[j] * f(t0 + 0.5 * i * (t1 - t0), p0 + 0.5 * j * (p1 - p0));
  return sum * (t1 - t0) * (p1 - p0) / 36.0;
}

// Adaptive Simpson: accept a cell when its four children agree with it to 15·tol (the
// Richardson bound for Simpson's rule). The children's sum is returned without Richardson
// extrapolation, which can turn negative next to a peak.
template <typename F>
double adaptive(const F& f, double t0, double t1, double p0, double p1, double whole, double tol,
                int depth) {
  double tm = 0.5 * (t0 + t1), pm = 0.5 * (p0 + p1);
  double s[4] = {simpson(f, t0, tm, p0, pm), simpson(f, tm, t1, p0, pm), simpson(f, t0, tm, pm, p1),
                 simpson(f, tm, t1, pm, p1)};
  double sum = s[0] + s[1] + s[2] + s[3];
  if (depth <= 0 || std::fabs(sum - whole) <= 15.0 * tol) return sum;
  double ts[4][2] = {{t0, tm}, {tm, t1}, {t0, tm}, {tm, t1}};
  double ps[4][2] = {{p0, pm}, {p0, pm}, {pm, p1}, {pm, p1}};
  double r = 0;
  for (int k = 0; k < 4; ++k)
    r += adaptive(f, ts[k][0], ts[k][1], ps[k][0], ps[k][1], s[k], tol / 4, depth - 1);
  return r;
}

// ∫ pdf over every bin, as ∫∫ pdf sin θ' dθ' dφ' (in θ' the integrand stays smooth at the
// binning poles, where cos θ' has a square-root singularity). The integrand is first tabulated
// on a grid of kSub × kSub Simpson cells per bin, uniform in θ' within each bin (rows are not
// shared between θ' bins, whose order runs against θ'), so a peak
// narrower than a bin cannot hide between nodes; a bin whose fine estimate agrees with the
// estimate from every other node is accepted, the rest are refined cell by cell with adaptive
// Simpson. Tolerance 1e-4 relative (≥ 1e-7 absolute): at N = 5·10⁵ samples the resulting count
// errors are ≪ √(expected count). The hemispheres z > 0 (φ' ∈ (0, π)) and z < 0 have separate
// grids whose edge nodes sit just inside the half, so that a pdf that jumps at the horizon is
// sampled from the correct side there.
template <typename F>
std::vector<double> integrateBins(const F& pdf) {
  constexpr int kSub = 8, kPerBin = 2 * kSub, kHalfBins = kPhiBins / 2;
  constexpr int nt = kCosBins * (kPerBin + 1), np = kHalfBins * kPerBin + 1;
  constexpr double kEdge = 2e-5;  // z = sin θ' sin φ' stays above kMinCosTheta
  const double hp = kPiD / (np - 1);
  std::vector<double> bins(kCosBins * kPhiBins);
  std::vector<double> grid(static_cast<size_t>(nt) * np);
  // Bin ic spans cos θ' ∈ [c0, c1], i.e. θ' ∈ [acos c1, acos c0].
  auto binTheta = [&](int ic, double* t0, double* t1) {
    *t0 = std::acos(-1.0 + 2.0 * (ic + 1) / kCosBins);
    *t1 = std::acos(-1.0 + 2.0 * ic / kCosBins);
  };
  for (int half = 0; half < 2; ++half) {
    // φ is local to the half, in [0, π].
    auto g = [&](double theta, double phi) {
      phi = std::clamp(phi, kEdge, kPiD - kEdge) + half * kPiD;
      return pdf(std::cos(theta), phi) * std::sin(theta);
    };
    for (int ic = 0; ic < kCosBins; ++ic) {
      double t0, t1;
      binTheta(ic, &t0, &t1);
      for (int a = 0; a <= kPerBin; ++a)
        for (int j = 0; j < np; ++j)
          grid[static_cast<size_t>(ic * (kPerBin + 1) + a) * np + j] =
              g(t0 + a * (t1 - t0) / kPerBin, j * hp);
    }
    auto node = [&](int i, int j) { return grid[static_cast<size_t>(i) * np + j]; };
    // Composite Simpson over cells of 2·step grid intervals on the bin starting at (i0, j0).
    auto composite = [&](int i0, int j0, double ht, int cells, int step) {
      double sum = 0;
      for (int a = 0; a <= 2 * cells; ++a)
        for (int b = 0; b <= 2 * cells; ++b) {
          double wa = (a == 0 || a == 2 * cells) ? 1 : (a % 2 ? 4 : 2);
          double wb = (b == 0 || b == 2 * cells) ? 1 : (b % 2 ? 4 : 2);
          sum += wa * wb * node(i0 + a * step, j0 + b * step);
        }
      return sum * (step * ht) * (step * hp) / 9.0;
    };
    for (int ic = 0; ic < kCosBins; ++ic) {
      double t0, t1;
      binTheta(ic, &t0, &t1);
      double ht = (t1 - t0) / kPerBin;
      for (int k = 0; k < kHalfBins; ++k) {
        int i0 = ic * (kPerBin + 1), j0 = k * kPerBin;
        double fine = composite(i0, j0, ht, kSub, 1), coarse = composite(i0, j0, ht, kSub / 2, 2);
        double tol = std::max(1e-7, 1e-4 * fine);
        double v = fine;
        if (std::fabs(fine - coarse) > 15.0 * tol) {
          v = 0;
          for (int a = 0; a < kSub; ++a)
            for (int b = 0; b < kSub; ++b) {
              double ta = t0 + 2 * a * ht, pa = (j0 + 2 * b) * hp;
              double whole = simpson(g, ta, ta + 2 * ht, pa, pa + 2 * hp);
              v += adaptive(g, ta, ta + 2 * ht, pa, pa + 2 * hp, whole, tol / (kSub * kSub), 5);
            }
        }
        bins[ic * kPhiBins + half * kHalfBins + k] = std::max(v, 0.0);
      }
    }
  }
  return bins;
}

struct ChiConfig {
  BsdfParams p;
  vec3 wo;
};

struct ChiResult {
  double chi2 = 0, pValue = 1, pdfMass = 0;
  int dof = 0;
  uint64_t zeroPdfHits = 0;  // samples landing in a bin where the pdf integrates to 0
};

// Samples from `sampler`, expected counts from the pdf of `cfg` (the same block except in the
// test that checks a mismatch is caught).
ChiResult runChiSquare(const ChiConfig& sampler, const ChiConfig& cfg, uint64_t seed, int samples) {
  std::vector<double> observed(kCosBins * kPhiBins + 1, 0.0);
  Rng rng(seed);
  for (int s = 0; s < samples; ++s) {
    float uLobe = rng.uniform();
    vec2 u(rng.uniform(), rng.uniform());
    BsdfSample bs;
    if (bsdfSample(sampler.p, sampler.wo, uLobe, u, TransportMode::Radiance, &bs))
      observed[binIndex(bs.wi)] += 1;
    else
      observed.back() += 1;
  }

  auto pdf = [&](double c, double phi) {
    return static_cast<double>(bsdfPdf(cfg.p, cfg.wo, binDirection(c, phi)));
  };
  std::vector<double> expected = integrateBins(pdf);
  double mass = 0;
  for (double e : expected) mass += e;
  expected.push_back(0.0);
  expected.back() = std::max(0.0, 1.0 - mass);

  ChiResult r;
  r.pdfMass = mass;
  double pooledO = 0, pooledE = 0;
  int kept = 0;
  for (size_t k = 0; k < observed.size(); ++k) {
    double e = expected[k] * samples;
    if (e <= 0.0 && observed[k] > 0) r.zeroPdfHits += static_cast<uint64_t>(observed[k]);
    if (e < kMinExpected) {
      pooledO += observed[k];
      pooledE += e;
      continue;
    }
    r.chi2 += (observed[k] - e) * (observed[k] - e) / e;
    ++kept;
  }
  if (pooledE > 0.0) {
    r.chi2 += (pooledO - pooledE) * (pooledO - pooledE) / pooledE;
    ++kept;
  } else if (pooledO > 0) {
    r.chi2 = INFINITY;
  }
  r.dof = kept - 1;
  r.pValue = r.dof > 0 ? gammaQ(0.5 * r.dof, 0.5 * r.chi2) : 1.0;
  return r;
}

// Azimuth of wo: keeps grazing lobes (near −wo's azimuth) away from the binning poles ±x.
constexpr float kPhiO = 0.8f;

std::vector<ChiConfig> chiConfigs() {
  std::vector<ChiConfig> configs;
  // Reflection kinds: normal, oblique, grazing, and from below (they are two-sided).
  const float reflectionThetas[] = {0.f, 50.f, 85.f, 89.5f, 130.f};
  const float roughnesses[] = {0.2f, 0.5f, 0.9f};  // alpha 0.04, 0.25, 0.81
  for (float t : reflectionThetas)
    configs.push_back({whiteParams(MaterialKind::Diffuse), directionAtDegrees(t, kPhiO)});
  for (MaterialKind k : {MaterialKind::Plastic, MaterialKind::Conductor, MaterialKind::MetalMix})
    for (float r : roughnesses)
      for (float t : reflectionThetas) {
        BsdfParams p = whiteParams(k, r);
        p.baseColor = vec3(0.7f, 0.5f, 0.3f);  // coloured, so lobe choice is not trivial
        configs.push_back({p, directionAtDegrees(t, kPhiO)});
      }
  // Dielectric: from outside, and from inside below and beyond the critical angle (41.8°).
  const float dielectricThetas[] = {0.f, 50.f, 85.f, 160.f, 130.f, 95.f};
  for (float r : roughnesses)
    for (float t : dielectricThetas)
      configs.push_back(
          {whiteParams(MaterialKind::RoughDielectric, r), directionAtDegrees(t, kPhiO)});
  return configs;
}

TEST(BsdfChiSquare, SamplersMatchTheirPdfs) {
  auto start = std::chrono::steady_clock::now();
  std::vector<ChiConfig> configs = chiConfigs();
  std::vector<ChiResult> results(configs.size());
  tbb::parallel_for(size_t(0), configs.size(), [&](size_t i) {
    results[i] = runChiSquare(configs[i], configs[i], hashIndices(0xC415, i), kSamples);
  });
  const double threshold = kSignificance / static_cast<double>(configs.size());
  for (size_t i = 0; i < configs.size(); ++i) {
    const ChiResult& r = results[i];
    SCOPED_TRACE(describe(configs[i].p, configs[i].wo));
    EXPECT_EQ(r.zeroPdfHits, 0u);
    EXPECT_LE(r.pdfMass, 1.0 + 1e-3) << "pdf integrates to more than 1";
    EXPECT_GE(r.pValue, threshold) << "chi2 " << r.chi2 << " dof " << r.dof;
    std::printf("%-60s chi2 %9.1f dof %5d p %.3g mass %.5f\n",
                describe(configs[i].p, configs[i].wo).c_str(), r.chi2, r.dof, r.pValue, r.pdfMass);
  }
  std::printf("%zu configurations, Bonferroni threshold %.2g, %.1f s\n", configs.size(), threshold,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// The test itself must be able to fail: samples of a narrower lobe checked against the pdf of
// a wider one are rejected, and the gamma function behind the p-value matches closed forms.
TEST(BsdfChiSquare, DetectsAMismatchedPdf) {
  EXPECT_NEAR(gammaQ(1.0, 2.0), std::exp(-2.0), 1e-12);       // dof 2: Q = e^{−χ²/2}
  EXPECT_NEAR(gammaQ(0.5, 0.5 * 3.841), 0.05, 1e-4);          // dof 1 at the 95 % quantile
  EXPECT_NEAR(gammaQ(0.5 * 100, 0.5 * 135.807), 0.01, 1e-4);  // dof 100 at the 99 % quantile
  ChiConfig density{whiteParams(MaterialKind::Conductor, 0.5f), directionAtDegrees(40.f)};
  ChiConfig sampler = density;
  sampler.p.alpha = 0.45f * 0.45f;
  ChiResult r = runChiSquare(sampler, density, 7, kSamples / 10);
  EXPECT_LT(r.pValue, 1e-6) << "chi2 " << r.chi2 << " dof " << r.dof;
}

}  // namespace
}  // namespace quartet::testing

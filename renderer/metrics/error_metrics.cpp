#include "metrics/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace quartet {

ErrorMetrics computeErrorMetrics(std::span<const float> image, std::span<const float> reference,
                                 std::span<const unsigned char> mask) {
  if (image.size() != reference.size() || image.size() % 3 != 0)
    throw std::invalid_argument("error metrics: image and reference differ in size");
  const size_t n = image.size() / 3;
  if (!mask.empty() && mask.size() != n)
    throw std::invalid_argument("error metrics: mask size differs");
  constexpr double kRelEpsilon = 1e-2, kFineEpsilon = 1e-3;
  ErrorMetrics m;
  double rel = 0.0, relFine = 0.0, sq = 0.0, ape = 0.0, sumImage = 0.0, sumRef = 0.0;
  std::vector<std::pair<float, float>> byLuminance;  // (reference luminance, pixel relMSE sum)
  byLuminance.reserve(n);
  for (size_t p = 0; p < n; ++p) {
    if (!mask.empty() && !mask[p]) continue;
    bool finite = true;
    for (int c = 0; c < 3; ++c)
      finite = finite && std::isfinite(image[3 * p + c]) && std::isfinite(reference[3 * p + c]);
    if (!finite) continue;
    double pixelRel = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double x = image[3 * p + c], r = reference[3 * p + c], d = x - r;
      const double e = d * d / (r * r + kRelEpsilon);
      rel += e;
      pixelRel += e;
      relFine += d * d / (r * r + kFineEpsilon);
      sq += d * d;
      ape += std::fabs(d) / (std::fabs(r) + kRelEpsilon);
      sumImage += x;
      sumRef += r;
    }
    const float luminance = 0.2126f * reference[3 * p] + 0.7152f * reference[3 * p + 1] +
                            0.0722f * reference[3 * p + 2];
    byLuminance.emplace_back(luminance, static_cast<float>(pixelRel));
    ++m.pixels;
  }
  if (m.pixels == 0) return m;
  const double k = 3.0 * double(m.pixels);
  m.relMse = rel / k;
  m.relMseFine = relFine / k;
  std::sort(byLuminance.begin(), byLuminance.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t q = 0; q < m.relMseByQuintile.size(); ++q) {
    const size_t begin = byLuminance.size() * q / 5, end = byLuminance.size() * (q + 1) / 5;
    double sum = 0.0;
    for (size_t i = begin; i < end; ++i) sum += byLuminance[i].second;
    m.relMseByQuintile[q] = end > begin ? sum / (3.0 * double(end - begin)) : 0.0;
  }
  m.rmse = std::sqrt(sq / k);
  m.mape = ape / k;
  m.meanImage = sumImage / k;
  m.meanReference = sumRef / k;
  return m;
}

}  // namespace quartet

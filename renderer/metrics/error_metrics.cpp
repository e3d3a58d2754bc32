#include "metrics/error_metrics.h"

#include <cmath>
#include <stdexcept>

namespace quartet {

ErrorMetrics computeErrorMetrics(std::span<const float> image, std::span<const float> reference,
                                 std::span<const unsigned char> mask) {
  if (image.size() != reference.size() || image.size() % 3 != 0)
    throw std::invalid_argument("error metrics: image and reference differ in size");
  const size_t n = image.size() / 3;
  if (!mask.empty() && mask.size() != n) throw std::invalid_argument("error metrics: mask size differs");
  constexpr double kRelEpsilon = 1e-2;
  ErrorMetrics m;
  double rel = 0.0, sq = 0.0, ape = 0.0, sumImage = 0.0, sumRef = 0.0;
  for (size_t p = 0; p < n; ++p) {
    if (!mask.empty() && !mask[p]) continue;
    bool finite = true;
    for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(image[3 * p + c]) && std::isfinite(reference[3 * p + c]);
    if (!finite) continue;
    for (int c = 0; c < 3; ++c) {
      const double x = image[3 * p + c], r = reference[3 * p + c], d = x - r;
      rel += d * d / (r * r + kRelEpsilon);
      sq += d * d;
      ape += std::fabs(d) / (std::fabs(r) + kRelEpsilon);
      sumImage += x;
      sumRef += r;
    }
    ++m.pixels;
  }
  if (m.pixels == 0) return m;
  const double k = 3.0 * double(m.pixels);
  m.relMse = rel / k;
  m.rmse = std::sqrt(sq / k);
  m.mape = ape / k;
  m.meanImage = sumImage / k;
  m.meanReference = sumRef / k;
  return m;
}

}  // namespace quartet

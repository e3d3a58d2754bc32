#pragma once
// Image error metrics against a reference (method.md §8). relMSE is the quantity the spatial
// target equalizes: mean over pixels of (x − ref)² / (ref² + 1e-2), per channel averaged.
#include <span>
#include <string>

namespace quartet {

struct ErrorMetrics {
  double relMse = 0.0;
  double rmse = 0.0;
  double mape = 0.0;       // mean |x − ref| / (|ref| + 1e-2)
  double meanImage = 0.0;  // mean channel value of the image
  double meanReference = 0.0;
  size_t pixels = 0;       // pixels compared (inside the mask, finite in both)
};

// Interleaved RGB images of equal size; mask (optional, one byte per pixel) selects pixels.
ErrorMetrics computeErrorMetrics(std::span<const float> image, std::span<const float> reference,
                                 std::span<const unsigned char> mask = {});

}  // namespace quartet

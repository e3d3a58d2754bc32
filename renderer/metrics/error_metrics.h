#pragma once
// Image error metrics against a reference (method.md §8). relMSE is the quantity the spatial
// target equalizes: mean over pixels of (x − ref)² / (ref² + 1e-2), per channel averaged.
#include <array>
#include <span>
#include <string>

namespace quartet {

struct ErrorMetrics {
  double relMse = 0.0;
  double relMseFine =
      0.0;  // the same with ε = 1e-3: weighs dark pixels more (the seed code's second column)
  // relMSE (ε = 1e-2) over the fifths of the compared pixels ordered by reference luminance,
  // darkest first: the spatial target exists to equalise relative error across them.
  std::array<double, 5> relMseByQuintile{};
  double rmse = 0.0;
  double mape = 0.0;       // mean |x − ref| / (|ref| + 1e-2)
  double meanImage = 0.0;  // mean channel value of the image
  double meanReference = 0.0;
  size_t pixels = 0;  // pixels compared (inside the mask, finite in both)
};

// Interleaved RGB images of equal size; mask (optional, one byte per pixel) selects pixels.
ErrorMetrics computeErrorMetrics(std::span<const float> image, std::span<const float> reference,
                                 std::span<const unsigned char> mask = {});

}  // namespace quartet

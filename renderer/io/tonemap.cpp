#include "io/tonemap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace quartet {

std::string_view toneCurveName(ToneCurve curve) {
  switch (curve) {
    case ToneCurve::Clamp:
      return "clamp";
    case ToneCurve::AcesFilmic:
      return "aces";
  }
  return "clamp";
}

std::optional<ToneCurve> parseToneCurve(std::string_view name) {
  if (name == "clamp") return ToneCurve::Clamp;
  if (name == "aces") return ToneCurve::AcesFilmic;
  return std::nullopt;
}

float applyToneCurve(ToneCurve curve, float linear) {
  if (!(linear > 0.f)) return 0.f;  // negatives, and NaN should one slip past the caller
  float x = linear;
  if (curve == ToneCurve::AcesFilmic) {
    // Beyond x = 8 the curve is above 1 already; stopping there keeps x^2 from overflowing to
    // inf/inf = NaN for huge or infinite inputs.
    if (x >= 8.f) return 1.f;
    // Narkowicz, "ACES Filmic Tone Mapping Curve" (2016): a rational fit of the ACES RRT+ODT,
    // f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14). Its derivative's numerator is
    // 1.408x^2 + 0.7028x + 0.0042 (the cubic terms cancel), so f rises monotonically on x >= 0
    // from f(0) = 0 and crosses 1 near x = 7.24, where the clamp takes over.
    x = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
  }
  return std::min(x, 1.f);
}

float srgbEncode(float displayLinear) {
  float v = std::clamp(displayLinear, 0.f, 1.f);
  if (v <= 0.0031308f) return 12.92f * v;
  return 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

std::uint8_t quantizeTo8Bit(float encoded) {
  float v = std::clamp(encoded, 0.f, 1.f);
  return static_cast<std::uint8_t>(std::floor(v * 255.f + 0.5f));
}

DisplayImage applyDisplayTransform(const Image& image, const DisplayTransform& transform) {
  if (image.rgb.size() != 3 * image.pixelCount()) {
    throw std::invalid_argument("applyDisplayTransform: image holds " +
                                std::to_string(image.rgb.size()) + " floats, expected " +
                                std::to_string(3 * image.pixelCount()));
  }
  DisplayImage out{image.width, image.height, {}, 0, 0};
  out.rgb.resize(image.pixelCount() * 3);
  const float scale = std::exp2(transform.exposureStops);
  for (std::size_t pixel = 0; pixel < image.pixelCount(); ++pixel) {
    bool hasNan = false;
    bool hasInfinity = false;
    for (std::size_t c = 0; c < 3; ++c) {
      float value = image.rgb[3 * pixel + c];
      if (std::isnan(value)) {
        hasNan = true;
        value = 0.f;
      } else if (std::isinf(value)) {
        hasInfinity = true;
      }
      // +inf survives the scaling and both curves as 1 (white); -inf clamps to 0 like any
      // negative value.
      float display = applyToneCurve(transform.curve, value * scale);
      out.rgb[3 * pixel + c] = quantizeTo8Bit(srgbEncode(display));
    }
    out.nanPixels += hasNan;
    out.infinitePixels += hasInfinity;
  }
  return out;
}

}  // namespace quartet

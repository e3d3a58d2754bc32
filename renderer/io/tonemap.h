#pragma once
// The display transform of Quartet's PNGs; shaders/display.frag mirrors it step for step, so a
// PNG and the viewer show the same pixels for the same settings.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "io/image.h"

namespace quartet {

enum class ToneCurve { Clamp, AcesFilmic };

std::string_view toneCurveName(ToneCurve curve);  // "clamp", "aces"
std::optional<ToneCurve> parseToneCurve(std::string_view name);

struct DisplayTransform {
  float exposureStops = 0.f;  // linear values are scaled by 2^exposureStops
  ToneCurve curve = ToneCurve::Clamp;
};

// Maps a linear value in [0, inf) to display-linear [0, 1].
float applyToneCurve(ToneCurve curve, float linear);
// The exact piecewise sRGB encoding (IEC 61966-2-1), not the gamma-2.2 approximation.
float srgbEncode(float displayLinear);
// Round to nearest of an encoded value clamped to [0, 1].
std::uint8_t quantizeTo8Bit(float encoded);

// 8-bit sRGB, three bytes per pixel, same layout as Image. Non-finite input never comes from the
// film by design, so it is counted and made harmless rather than highlighted: NaN shows as 0 and
// +inf as full white, per channel.
struct DisplayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  std::size_t nanPixels = 0;       // pixels with at least one NaN channel
  std::size_t infinitePixels = 0;  // pixels with at least one +-inf channel
};

DisplayImage applyDisplayTransform(const Image& image, const DisplayTransform& transform);

}  // namespace quartet

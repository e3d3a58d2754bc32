#include "io/tonemap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace quartet {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

std::uint8_t displayByte(float linear, float exposureStops = 0.f,
                         ToneCurve curve = ToneCurve::Clamp) {
  return quantizeTo8Bit(srgbEncode(applyToneCurve(curve, linear * std::exp2(exposureStops))));
}

TEST(Tonemap, SrgbKnownPoints) {
  // Values from the IEC 61966-2-1 formula evaluated in double precision.
  EXPECT_EQ(srgbEncode(0.f), 0.f);
  EXPECT_NEAR(srgbEncode(1.f), 1.f, 1e-6f);
  EXPECT_NEAR(srgbEncode(0.5f), 0.7353570f, 1e-6f);
  EXPECT_NEAR(srgbEncode(0.18f), 0.4613561f, 1e-6f);
  EXPECT_NEAR(srgbEncode(0.001f), 0.01292f, 1e-7f);  // linear segment, 12.92 x
  EXPECT_EQ(displayByte(0.f), 0);
  EXPECT_EQ(displayByte(1.f), 255);
  EXPECT_EQ(displayByte(0.5f), 188);    // 187.516
  EXPECT_EQ(displayByte(0.18f), 118);   // 117.646
  EXPECT_EQ(displayByte(0.214f), 127);  // 127.489: just below the rounding boundary
}

TEST(Tonemap, SrgbIsContinuousAtTheKnee) {
  // The standard's rounded constants leave the power branch 3e-8 below the linear one at the
  // knee 0.0031308 (0.04044991 vs 0.04044994 in double precision): continuous to 1e-7, a jump
  // far below one 8-bit step (3.9e-3), but not monotone at the last float ulp.
  const float knee = 0.0031308f;
  EXPECT_NEAR(srgbEncode(knee), 12.92f * knee, 1e-7f);
  const float below = std::nextafter(knee, 0.f);
  const float above = std::nextafter(knee, 1.f);
  EXPECT_NEAR(srgbEncode(above), 0.0404499f, 1e-7f);
  EXPECT_NEAR(srgbEncode(above), srgbEncode(below), 1e-7f);
  EXPECT_EQ(displayByte(knee), 10);  // 10.315
}

TEST(Tonemap, SrgbIsMonotone) {
  float previous = -1.f;
  for (int i = 0; i <= 100000; ++i) {
    float encoded = srgbEncode(static_cast<float>(i) / 100000.f);
    ASSERT_GE(encoded, previous) << i;
    previous = encoded;
  }
}

TEST(Tonemap, QuantizationRoundsToNearest) {
  EXPECT_EQ(quantizeTo8Bit(0.49f / 255.f), 0);
  EXPECT_EQ(quantizeTo8Bit(0.51f / 255.f), 1);
  EXPECT_EQ(quantizeTo8Bit(254.49f / 255.f), 254);
  EXPECT_EQ(quantizeTo8Bit(254.51f / 255.f), 255);
  EXPECT_EQ(quantizeTo8Bit(-0.2f), 0);
  EXPECT_EQ(quantizeTo8Bit(1.7f), 255);
}

TEST(Tonemap, ExposureIsInStops) {
  EXPECT_EQ(displayByte(0.25f, 1.f), 188);  // 0.25 * 2 = 0.5
  EXPECT_EQ(displayByte(1.f, -1.f), 188);
  EXPECT_EQ(displayByte(0.125f, 2.f), 188);
  EXPECT_EQ(displayByte(0.5f, 1.f), 255);  // clamped
}

TEST(Tonemap, ClampCurve) {
  EXPECT_EQ(applyToneCurve(ToneCurve::Clamp, -3.f), 0.f);
  EXPECT_EQ(applyToneCurve(ToneCurve::Clamp, 0.3f), 0.3f);
  EXPECT_EQ(applyToneCurve(ToneCurve::Clamp, 4.f), 1.f);
  EXPECT_EQ(applyToneCurve(ToneCurve::Clamp, kInf), 1.f);
  EXPECT_EQ(applyToneCurve(ToneCurve::Clamp, kNan), 0.f);
}

TEST(Tonemap, AcesFilmicIsMonotoneAndInUnitInterval) {
  EXPECT_EQ(applyToneCurve(ToneCurve::AcesFilmic, 0.f), 0.f);
  // f(1) = 2.54 / 3.16 from Narkowicz's coefficients.
  EXPECT_NEAR(applyToneCurve(ToneCurve::AcesFilmic, 1.f), 2.54f / 3.16f, 1e-6f);
  float previous = 0.f;
  // Log-spaced from 1e-6 to 1e6: covers the toe, the shoulder and the clamp near x = 7.24.
  for (int i = 0; i <= 12000; ++i) {
    float x = std::pow(10.f, -6.f + static_cast<float>(i) * 1e-3f);
    float y = applyToneCurve(ToneCurve::AcesFilmic, x);
    ASSERT_GE(y, previous) << "x = " << x;
    ASSERT_GE(y, 0.f);
    ASSERT_LE(y, 1.f);
    previous = y;
  }
  EXPECT_EQ(previous, 1.f);
  EXPECT_EQ(applyToneCurve(ToneCurve::AcesFilmic, 1e30f), 1.f);
  EXPECT_EQ(applyToneCurve(ToneCurve::AcesFilmic, std::numeric_limits<float>::max()), 1.f);
  EXPECT_EQ(applyToneCurve(ToneCurve::AcesFilmic, kInf), 1.f);
  EXPECT_EQ(applyToneCurve(ToneCurve::AcesFilmic, -1.f), 0.f);
  // The early exit at x = 8 must not make a step: the curve is already at 1 there.
  EXPECT_EQ(applyToneCurve(ToneCurve::AcesFilmic, std::nextafter(8.f, 0.f)), 1.f);
  EXPECT_LT(applyToneCurve(ToneCurve::AcesFilmic, 7.f), 1.f);
}

TEST(Tonemap, ToneCurveNamesRoundTrip) {
  for (ToneCurve curve : {ToneCurve::Clamp, ToneCurve::AcesFilmic}) {
    EXPECT_EQ(parseToneCurve(toneCurveName(curve)), curve);
  }
  EXPECT_FALSE(parseToneCurve("reinhard").has_value());
}

TEST(Tonemap, NonFinitePixelsAreCountedAndMadeHarmless) {
  Image image = Image::filled(3, 2, vec3(0.5f));
  image.set(0, 0, vec3(kNan, 0.5f, 0.5f));
  image.set(1, 0, vec3(kNan, kNan, kNan));
  image.set(2, 0, vec3(kInf, 0.f, 0.f));
  image.set(0, 1, vec3(-kInf, 1.f, 0.f));
  DisplayImage display = applyDisplayTransform(image, {0.f, ToneCurve::Clamp});
  EXPECT_EQ(display.nanPixels, 2u);
  EXPECT_EQ(display.infinitePixels, 2u);
  auto pixel = [&](int x, int y, int c) { return display.rgb[3 * (y * 3 + x) + c]; };
  EXPECT_EQ(pixel(0, 0, 0), 0);
  EXPECT_EQ(pixel(0, 0, 1), 188);
  EXPECT_EQ(pixel(1, 0, 2), 0);
  EXPECT_EQ(pixel(2, 0, 0), 255);
  EXPECT_EQ(pixel(2, 0, 1), 0);
  EXPECT_EQ(pixel(0, 1, 0), 0);
  EXPECT_EQ(pixel(0, 1, 1), 255);
  EXPECT_EQ(pixel(2, 1, 2), 188);

  DisplayImage filmic = applyDisplayTransform(image, {3.f, ToneCurve::AcesFilmic});
  EXPECT_EQ(filmic.nanPixels, 2u);
  EXPECT_EQ(filmic.rgb[0], 0);
  EXPECT_EQ(filmic.rgb[3 * 2], 255);
}

TEST(Tonemap, RejectsImageWithWrongBufferSize) {
  Image image{4, 4, std::vector<float>(10)};
  EXPECT_THROW(applyDisplayTransform(image, {}), std::invalid_argument);
}

}  // namespace
}  // namespace quartet

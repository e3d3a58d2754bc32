// shaders/display.frag under OSMesa: a known float image must come out as the bytes the CPU
// display transform (renderer/io/tonemap.cpp) produces, and as the documented false-colour ramp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "gl_display.h"
#include "io/tonemap.h"
#include "osmesa_context.h"

namespace quartet {
namespace {

constexpr int kWidth = 32, kHeight = 8;

// Edge cases first (zero, the sRGB linear segment and its knee, the ACES guard at 8, huge,
// non-finite, negative), then seeded random values over [0, 4].
Image knownImage() {
  const float inf = std::numeric_limits<float>::infinity(),
              nan = std::numeric_limits<float>::quiet_NaN();
  const float special[] = {0.f,   1e-4f, 0.001f, 0.0031308f, 0.004f, 0.01f,  0.05f, 0.1f,
                           0.18f, 0.25f, 0.5f,   0.75f,      0.9f,   0.999f, 1.f,   1.5f,
                           2.f,   4.f,   7.2f,   7.99f,      8.f,    9.f,    100.f, 1e30f,
                           inf,   -1.f,  -inf,   nan,        3e-3f,  0.3f};
  Image image = Image::filled(kWidth, kHeight);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 4.f);
  size_t k = 0;
  for (float& v : image.rgb) v = k < std::size(special) * 3 ? special[(k++) / 3] : u(rng);
  // Mixed channels in a few pixels: NaN in one channel only, inf in another.
  image.set(0, 7, vec3(0.5f, nan, 2.f));
  image.set(1, 7, vec3(inf, 0.25f, -2.f));
  return image;
}

std::vector<uint8_t> render(GlDisplay& display, const DisplaySettings& settings) {
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  display.draw(settings, DisplayQuad{});
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  std::vector<uint8_t> out(size_t(kWidth) * kHeight * 4), bottomUp(out.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  for (int y = 0; y < kHeight; ++y)
    std::copy_n(bottomUp.begin() + (kHeight - 1 - y) * kWidth * 4, kWidth * 4,
                out.begin() + y * kWidth * 4);
  return out;
}

// The ramp of display.frag, written out independently for the test.
vec3 heatRamp(float t) {
  const vec3 stops[5] = {vec3(0.f), vec3(0.f, 0.f, 1.f), vec3(0.f, 1.f, 0.f), vec3(1.f, 1.f, 0.f),
                         vec3(1.f, 0.f, 0.f)};
  const float x = std::clamp(t, 0.f, 1.f) * 4.f;
  const int i = std::min(int(std::floor(x)), 3);
  return glm::mix(stops[i], stops[i + 1], x - float(i));
}

class DisplayShader : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(context_.ok()) << "no OSMesa 3.3 core context with an RGBA8 framebuffer";
    const std::string problem = display_.init();
    ASSERT_EQ(problem, "");
    display_.uploadImage(image_);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  test::OsMesaContext context_{kWidth, kHeight};
  GlDisplay display_;
  Image image_ = knownImage();
};

TEST_F(DisplayShader, ColourMatchesTheCpuDisplayTransformByteForByte) {
  for (ToneCurve curve : {ToneCurve::Clamp, ToneCurve::AcesFilmic}) {
    for (float exposure : {0.f, 1.5f, -2.f, 4.f}) {
      DisplaySettings s;
      s.exposureStops = exposure;
      s.curve = curve;
      const std::vector<uint8_t> gpu = render(display_, s);
      const DisplayImage cpu = applyDisplayTransform(image_, {exposure, curve});
      // GPU pow() and the framebuffer's rounding may differ from libm's in the last bit, which
      // can move a value sitting on a rounding boundary by one step; nothing may move by two.
      int offByOne = 0;
      for (size_t p = 0; p < image_.pixelCount(); ++p) {
        for (int c = 0; c < 3; ++c) {
          const int d = int(gpu[4 * p + c]) - int(cpu.rgb[3 * p + c]);
          ASSERT_LE(std::abs(d), 1)
              << "pixel " << p << " channel " << c << " value " << image_.rgb[3 * p + c]
              << " exposure " << exposure << " curve " << toneCurveName(curve);
          offByOne += d != 0;
        }
        EXPECT_EQ(gpu[4 * p + 3], 255);
      }
      EXPECT_LE(offByOne, int(image_.rgb.size() / 50)) << "more than 2% of channels off by one";
    }
  }
}

TEST_F(DisplayShader, NonFiniteAndNegativeValuesShowAsTonemapCppSays) {
  const std::vector<uint8_t> gpu = render(display_, DisplaySettings{});
  auto byteOf = [&](size_t valueIndex) {
    return gpu[4 * (valueIndex) + 0];
  };  // special values fill whole pixels
  EXPECT_EQ(byteOf(24), 255) << "+inf is white";
  EXPECT_EQ(byteOf(25), 0) << "negative is black";
  EXPECT_EQ(byteOf(26), 0) << "-inf is black";
  EXPECT_EQ(byteOf(27), 0) << "NaN is black";
  const size_t nanPixel = 7 * kWidth;  // (0, 7): (0.5, NaN, 2)
  EXPECT_EQ(gpu[4 * nanPixel + 1], 0);
  EXPECT_EQ(gpu[4 * nanPixel + 2], 255);
  EXPECT_EQ(gpu[4 * nanPixel + 0], quantizeTo8Bit(srgbEncode(0.5f)));
}

TEST_F(DisplayShader, FalseColourIsTheLog2LuminanceRamp) {
  DisplaySettings s;
  s.mode = DisplayMode::FalseColor;
  s.falseColorMinStops = -8.f;
  s.falseColorMaxStops = 4.f;
  s.exposureStops = 3.f;  // false colour reads absolute luminance: exposure must not matter
  const std::vector<uint8_t> gpu = render(display_, s);
  for (size_t p = 0; p < image_.pixelCount(); ++p) {
    vec3 c = image_.at(int(p % kWidth), int(p / kWidth));
    for (int k = 0; k < 3; ++k)
      if (std::isnan(c[k])) c[k] = 0.f;
    const float y = luminance(c);
    const float t = y > 0.f ? std::clamp((std::log2(y) + 8.f) / 12.f, 0.f, 1.f) : 0.f;
    const vec3 expected = heatRamp(t);
    for (int k = 0; k < 3; ++k)
      ASSERT_LE(std::abs(int(gpu[4 * p + k]) - int(quantizeTo8Bit(expected[k]))), 1)
          << "pixel " << p << " luminance " << y << " channel " << k;
  }
  // The ramp's landmarks: 2^-2 luminance sits at t = 1/2, pure green.
  Image grey = Image::filled(kWidth, kHeight, vec3(0.25f));
  display_.uploadImage(grey);
  const std::vector<uint8_t> mid = render(display_, s);
  EXPECT_EQ(mid[0], 0);
  EXPECT_EQ(mid[1], 255);
  EXPECT_EQ(mid[2], 0);
}

TEST_F(DisplayShader, DifferenceIsRedWhereBrighterAndBlueWhereDarker) {
  Image reference = Image::filled(kWidth, kHeight, vec3(0.5f));
  Image image = Image::filled(kWidth, kHeight, vec3(0.5f));
  image.set(0, 0, vec3(1.f));    // brighter by 0.5
  image.set(1, 0, vec3(0.25f));  // darker by 0.25
  display_.uploadImage(image);
  display_.uploadReference(&reference);
  DisplaySettings s;
  s.mode = DisplayMode::Difference;
  const std::vector<uint8_t> gpu = render(display_, s);
  EXPECT_EQ(gpu[0], quantizeTo8Bit(srgbEncode(0.5f)));
  EXPECT_EQ(gpu[2], 0);
  EXPECT_EQ(gpu[4 + 0], 0);
  EXPECT_EQ(gpu[4 + 2], quantizeTo8Bit(srgbEncode(0.25f)));
  EXPECT_EQ(gpu[8 + 0], 0) << "equal pixels are black";
  EXPECT_EQ(gpu[8 + 2], 0);
  s.mode = DisplayMode::RelativeError;
  const std::vector<uint8_t> rel = render(display_, s);
  // |1 - 0.5| / (0.5 + 0.01) ≈ 0.98 → log2 ≈ -0.03 → t ≈ 0.997: red.
  EXPECT_GE(rel[0], 250);
  EXPECT_LE(rel[1], 12);
  EXPECT_EQ(rel[8 + 0], 0);  // zero error: black
  display_.uploadReference(nullptr);
  const std::vector<uint8_t> fallback = render(display_, s);
  EXPECT_EQ(fallback[8], quantizeTo8Bit(srgbEncode(0.5f))) << "no reference: plain colour";
}

}  // namespace
}  // namespace quartet

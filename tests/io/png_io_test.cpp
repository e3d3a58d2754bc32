#include "io/png_io.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "scratch_dir.h"

namespace quartet {
namespace {

using test::ScratchDir;

TEST(PngIo, KnownValuesSurviveWriteAndRead) {
  ScratchDir dir;
  // 3x2 with every pixel different, so a flipped row or swapped channel shows.
  Image image = Image::filled(3, 2);
  image.set(0, 0, vec3(0.f, 1.f, 0.5f));
  image.set(1, 0, vec3(0.0031308f, 0.18f, 2.f));
  image.set(2, 0, vec3(0.25f, 0.f, 0.f));
  image.set(0, 1, vec3(1.f, 0.f, 0.f));
  image.set(1, 1, vec3(0.f, 0.f, 1.f));
  image.set(2, 1, vec3(-1.f, 0.001f, 0.214f));
  DisplayImage written = writePng(dir / "out.png", image, {0.f, ToneCurve::Clamp}, Overwrite::No);
  EXPECT_EQ(written.nanPixels, 0u);

  DisplayImage read = readPng(dir / "out.png");
  ASSERT_EQ(read.width, 3);
  ASSERT_EQ(read.height, 2);
  const std::vector<std::uint8_t> expected = {0,   255, 188, 10, 118, 255, 137, 0, 0,
                                              255, 0,   0,   0,  0,   255, 0,   3, 127};
  EXPECT_EQ(read.rgb, expected);
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.png"}));
}

TEST(PngIo, ExposureAppliesBeforeEncoding) {
  ScratchDir dir;
  Image image = Image::filled(2, 2, vec3(0.125f));
  writePng(dir / "out.png", image, {2.f, ToneCurve::Clamp}, Overwrite::No);
  DisplayImage read = readPng(dir / "out.png");
  for (std::uint8_t value : read.rgb) EXPECT_EQ(value, 188);
}

TEST(PngIo, ReportsNanPixels) {
  ScratchDir dir;
  Image image = Image::filled(4, 1, vec3(0.5f));
  image.set(2, 0, vec3(std::numeric_limits<float>::quiet_NaN()));
  DisplayImage written = writePng(dir / "out.png", image, {}, Overwrite::No);
  EXPECT_EQ(written.nanPixels, 1u);
  DisplayImage read = readPng(dir / "out.png");
  EXPECT_EQ(read.rgb[6], 0);
  EXPECT_EQ(read.rgb[3], 188);
}

TEST(PngIo, RefusesExistingFile) {
  ScratchDir dir;
  test::writeFileText(dir / "out.png", "keep");
  EXPECT_THROW(writePng(dir / "out.png", Image::filled(1, 1), {}, Overwrite::No),
               std::runtime_error);
  EXPECT_EQ(test::readFileText(dir / "out.png"), "keep");
  writePng(dir / "out.png", Image::filled(1, 1), {}, Overwrite::Yes);
  EXPECT_EQ(readPng(dir / "out.png").width, 1);
}

TEST(PngIo, ReadErrorNamesFile) {
  ScratchDir dir;
  test::writeFileText(dir / "bad.png", "not a png");
  try {
    readPng(dir / "bad.png");
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()).rfind((dir / "bad.png").string() + ": ", 0), 0u);
  }
}

}  // namespace
}  // namespace quartet

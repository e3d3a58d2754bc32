#include "io/output_set.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "io/exr_io.h"
#include "io/json_io.h"
#include "io/png_io.h"
#include "scratch_dir.h"

namespace quartet {
namespace {

using test::ScratchDir;

Image testImage() {
  Image image = Image::filled(4, 3, vec3(0.25f));
  image.set(1, 2, vec3(0.5f, 1.f, 0.f));
  image.set(3, 0, vec3(std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f));
  return image;
}

TEST(OutputSet, WritesAllThreeInNewDirectory) {
  ScratchDir dir;
  Image image = testImage();
  OutputSet set =
      writeOutputs(dir / "renders/cornell/final", image, {{"spp", 16}}, 1.f, Overwrite::No);
  EXPECT_EQ(set.exr, dir / "renders/cornell/final.exr");
  EXPECT_EQ(set.png, dir / "renders/cornell/final.png");
  EXPECT_EQ(set.json, dir / "renders/cornell/final.json");
  EXPECT_EQ(set.nanPixels, 1u);
  EXPECT_EQ(dir.listing(),
            (std::set<std::string>{"renders", "renders/cornell", "renders/cornell/final.exr",
                                   "renders/cornell/final.png", "renders/cornell/final.json"}));

  Image exr = readExr(set.exr);
  ASSERT_EQ(exr.rgb.size(), image.rgb.size());
  EXPECT_EQ(std::memcmp(exr.rgb.data(), image.rgb.data(), image.rgb.size() * sizeof(float)), 0);

  DisplayImage png = readPng(set.png);
  EXPECT_EQ(png.rgb, applyDisplayTransform(image, {1.f, ToneCurve::Clamp}).rgb);
  EXPECT_EQ(png.rgb[0], 188);  // 0.25 at +1 stop

  nlohmann::json json = readJson(set.json);
  EXPECT_EQ(json["spp"], 16);
  EXPECT_EQ(json["display"]["exposure_stops"], 1.0);
  EXPECT_EQ(json["display"]["tone_curve"], "clamp");
  EXPECT_EQ(json["display"]["nan_pixels"], 1);
}

TEST(OutputSet, RefusalWritesNothing) {
  ScratchDir dir;
  // Only the last of the three exists: the check must still come before the first write.
  test::writeFileText(dir / "out.json", "keep");
  try {
    writeOutputs(dir / "out", testImage(), {}, 0.f, Overwrite::No);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              (dir / "out.json").string() + ": already exists (use --overwrite)");
  }
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.json"}));
  EXPECT_EQ(test::readFileText(dir / "out.json"), "keep");

  // A refusal must not create the missing parent directory either.
  test::writeFileText(dir / "out.json", "keep");
  std::filesystem::create_directory(dir / "sub");
  test::writeFileText(dir / "sub/out.exr", "keep");
  EXPECT_THROW(writeOutputs(dir / "sub/out", testImage(), {}, 0.f, Overwrite::No),
               std::runtime_error);
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.json", "sub", "sub/out.exr"}));
}

TEST(OutputSet, OverwriteYesReplacesAll) {
  ScratchDir dir;
  for (const char* name : {"out.exr", "out.png", "out.json"}) test::writeFileText(dir / name, "x");
  OutputSet set = writeOutputs(dir / "out", testImage(), {{"run", 2}}, 0.f, Overwrite::Yes,
                               ToneCurve::AcesFilmic);
  EXPECT_EQ(readExr(set.exr).width, 4);
  EXPECT_EQ(readPng(set.png).height, 3);
  EXPECT_EQ(readJson(set.json)["display"]["tone_curve"], "aces");
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.exr", "out.png", "out.json"}));
}

TEST(OutputSet, PrefixWithDotKeepsIt) {
  ScratchDir dir;
  OutputSet set = writeOutputs(dir / "render.v2", testImage(), {}, 0.f, Overwrite::No);
  EXPECT_EQ(set.exr.filename(), "render.v2.exr");
  EXPECT_TRUE(std::filesystem::exists(dir / "render.v2.png"));
}

TEST(OutputSet, BadImageWritesNothing) {
  ScratchDir dir;
  Image broken{3, 3, std::vector<float>(4)};
  EXPECT_THROW(writeOutputs(dir / "new/out", broken, {}, 0.f, Overwrite::No), std::runtime_error);
  EXPECT_TRUE(dir.listing().empty());
}

TEST(OutputSet, UncreatableDirectoryGivesOneLineError) {
  ScratchDir dir;
  test::writeFileText(dir / "file", "");
  try {
    writeOutputs(dir / "file/sub/out", testImage(), {}, 0.f, Overwrite::No);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    std::string message = error.what();
    EXPECT_EQ(message.rfind((dir / "file/sub").string() + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"file"}));
}

}  // namespace
}  // namespace quartet

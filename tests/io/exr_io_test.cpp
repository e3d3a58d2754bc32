#include "io/exr_io.h"

#include <gtest/gtest.h>
#include <tinyexr.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sampling/rng.h"
#include "scratch_dir.h"

namespace quartet {
namespace {

using test::ScratchDir;

std::string errorMessageOf(const std::filesystem::path& path) {
  try {
    readExr(path);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  ADD_FAILURE() << "no std::runtime_error for " << path;
  return {};
}

// Writes an EXR the way other tools might: named channels in a given order and pixel type,
// straight through tinyexr, so the reader is tested against files Quartet did not write.
void writeExrWithChannels(const std::filesystem::path& path, int width, int height,
                          const std::vector<std::string>& names,
                          const std::vector<std::vector<float>>& planes, int storedType) {
  const int count = static_cast<int>(names.size());
  std::vector<EXRChannelInfo> channels(count);
  std::vector<unsigned char*> pointers(count);
  std::vector<int> inputTypes(count, TINYEXR_PIXELTYPE_FLOAT);
  std::vector<int> outputTypes(count, storedType);
  std::vector<std::vector<float>> copies = planes;
  for (int c = 0; c < count; ++c) {
    std::memset(&channels[c], 0, sizeof(EXRChannelInfo));
    std::strncpy(channels[c].name, names[c].c_str(), 255);
    pointers[c] = reinterpret_cast<unsigned char*>(copies[c].data());
  }
  EXRImage image;
  InitEXRImage(&image);
  image.images = pointers.data();
  image.width = width;
  image.height = height;
  image.num_channels = count;
  EXRHeader header;
  InitEXRHeader(&header);
  header.num_channels = count;
  header.channels = channels.data();
  header.pixel_types = inputTypes.data();
  header.requested_pixel_types = outputTypes.data();
  header.compression_type = TINYEXR_COMPRESSIONTYPE_NONE;
  const char* err = nullptr;
  ASSERT_EQ(SaveEXRImageToFile(&image, &header, path.c_str(), &err), TINYEXR_SUCCESS)
      << (err ? err : "");
}

std::vector<std::string> storedChannelNames(const std::filesystem::path& path) {
  EXRVersion version;
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  std::vector<std::string> names;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS) return names;
  if (ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    FreeEXRErrorMessage(err);
    return names;
  }
  for (int c = 0; c < header.num_channels; ++c) names.push_back(header.channels[c].name);
  FreeEXRHeader(&header);
  return names;
}

TEST(ExrIo, FloatRoundTripIsBitExact) {
  ScratchDir dir;
  // Non-square so a transposition shows; values spanning subnormals to huge, negatives and
  // infinities, all distinct, so a channel swap or lossy step shows.
  Image image = Image::filled(7, 5);
  Rng rng(0x5eed, 0);
  for (float& value : image.rgb) value = (rng.uniform() - 0.25f) * 1000.f;
  image.rgb[0] = 1e-40f;
  image.rgb[1] = std::numeric_limits<float>::max();
  image.rgb[2] = std::numeric_limits<float>::infinity();
  image.rgb[3] = -0.f;
  image.rgb[4] = 0.1f;
  writeExr(dir / "out.exr", image, Overwrite::No);
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.exr"}));

  Image read = readExr(dir / "out.exr");
  ASSERT_EQ(read.width, 7);
  ASSERT_EQ(read.height, 5);
  ASSERT_EQ(read.rgb.size(), image.rgb.size());
  EXPECT_EQ(std::memcmp(read.rgb.data(), image.rgb.data(), image.rgb.size() * sizeof(float)), 0);
  EXPECT_EQ(storedChannelNames(dir / "out.exr"), (std::vector<std::string>{"B", "G", "R"}));
}

TEST(ExrIo, NanSurvivesFloatRoundTrip) {
  ScratchDir dir;
  Image image = Image::filled(2, 1, vec3(1.f));
  image.set(1, 0, vec3(std::numeric_limits<float>::quiet_NaN(), 2.f, 3.f));
  writeExr(dir / "nan.exr", image, Overwrite::No);
  Image read = readExr(dir / "nan.exr");
  EXPECT_TRUE(std::isnan(read.at(1, 0).r));
  EXPECT_EQ(read.at(1, 0).g, 2.f);
}

TEST(ExrIo, HalfRoundTripKeepsHalfPrecision) {
  ScratchDir dir;
  Image image = Image::filled(4, 3);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    image.rgb[i] = 0.37f * static_cast<float>(i) + 0.01f;
  }
  image.rgb[0] = 0.5f;  // exactly representable in half
  writeExr(dir / "half.exr", image, Overwrite::No, ExrPixelType::Half);
  Image read = readExr(dir / "half.exr");
  EXPECT_EQ(read.rgb[0], 0.5f);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    // Half has an 11-bit significand: relative rounding error at most 2^-11.
    EXPECT_NEAR(read.rgb[i], image.rgb[i], std::abs(image.rgb[i]) * 0x1p-11f) << i;
  }
}

TEST(ExrIo, ReadsRgbaHalfInAnyChannelOrder) {
  ScratchDir dir;
  const int width = 3, height = 2;
  std::vector<float> r(6), g(6), b(6), a(6, 1.f);
  for (int i = 0; i < 6; ++i) {
    r[i] = 0.25f * i;
    g[i] = -1.f * i;
    b[i] = 8.f + i;
  }
  writeExrWithChannels(dir / "rgba.exr", width, height, {"A", "B", "G", "R"}, {a, b, g, r},
                       TINYEXR_PIXELTYPE_HALF);
  writeExrWithChannels(dir / "gar.exr", width, height, {"G", "A", "R", "B"}, {g, a, r, b},
                       TINYEXR_PIXELTYPE_FLOAT);
  for (const char* name : {"rgba.exr", "gar.exr"}) {
    Image read = readExr(dir / name);
    ASSERT_EQ(read.width, width) << name;
    ASSERT_EQ(read.height, height) << name;
    for (int i = 0; i < 6; ++i) {
      vec3 pixel = read.at(i % width, i / width);
      EXPECT_EQ(pixel.r, r[i]) << name << " pixel " << i;  // all exact in half
      EXPECT_EQ(pixel.g, g[i]) << name << " pixel " << i;
      EXPECT_EQ(pixel.b, b[i]) << name << " pixel " << i;
    }
  }
}

TEST(ExrIo, ReadsLuminanceOnlyAsGrey) {
  ScratchDir dir;
  writeExrWithChannels(dir / "y.exr", 2, 1, {"Y"}, {{0.5f, 2.f}}, TINYEXR_PIXELTYPE_FLOAT);
  Image read = readExr(dir / "y.exr");
  EXPECT_EQ(read.at(0, 0), vec3(0.5f));
  EXPECT_EQ(read.at(1, 0), vec3(2.f));
}

TEST(ExrIo, ErrorsAreOneLineNamingTheFile) {
  ScratchDir dir;
  std::string missing = errorMessageOf(dir / "missing.exr");
  EXPECT_EQ(missing.rfind((dir / "missing.exr").string() + ": ", 0), 0u) << missing;
  EXPECT_NE(missing.find("No such file or directory"), std::string::npos) << missing;

  test::writeFileText(dir / "text.exr", "hello, not an image");
  std::string garbage = errorMessageOf(dir / "text.exr");
  EXPECT_EQ(garbage, (dir / "text.exr").string() + ": not an OpenEXR file");

  writeExrWithChannels(dir / "depth.exr", 1, 1, {"Z"}, {{3.f}}, TINYEXR_PIXELTYPE_FLOAT);
  std::string noColour = errorMessageOf(dir / "depth.exr");
  EXPECT_EQ(noColour, (dir / "depth.exr").string() + ": no R, G, B or Y channels (has Z)");

  // A truncated file: valid header start, pixel data cut off.
  writeExr(dir / "full.exr", Image::filled(16, 16, vec3(1.f)), Overwrite::No);
  std::string bytes = test::readFileText(dir / "full.exr");
  test::writeFileText(dir / "cut.exr", bytes.substr(0, bytes.size() / 2));
  std::string truncated = errorMessageOf(dir / "cut.exr");
  EXPECT_EQ(truncated.rfind((dir / "cut.exr").string() + ": ", 0), 0u) << truncated;

  for (const std::string& message : {missing, garbage, noColour, truncated}) {
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ExrIo, WriteRefusesExistingAndBadImages) {
  ScratchDir dir;
  test::writeFileText(dir / "out.exr", "keep");
  EXPECT_THROW(writeExr(dir / "out.exr", Image::filled(1, 1), Overwrite::No), std::runtime_error);
  EXPECT_EQ(test::readFileText(dir / "out.exr"), "keep");

  Image wrongSize{2, 2, std::vector<float>(5)};
  EXPECT_THROW(writeExr(dir / "bad.exr", wrongSize, Overwrite::No), std::runtime_error);
  EXPECT_THROW(writeExr(dir / "empty.exr", Image{}, Overwrite::No), std::runtime_error);
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.exr"}));
}

}  // namespace
}  // namespace quartet

#include "bench/bench_reference.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "io/exr_io.h"
#include "io/png_io.h"

namespace quartet {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("quartet-bench-test-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(BenchReference, MissingReferenceNamesTheFile) {
  const fs::path dir = freshDir("missing");
  try {
    loadBenchReference(dir, "nope", 4, 4);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.exr"), std::string::npos) << e.what();
  }
}

TEST(BenchReference, WrongSizeIsRefused) {
  const fs::path dir = freshDir("size");
  writeExr(dir / "s.exr", Image::filled(4, 2, vec3(0.5f)), Overwrite::Yes);
  EXPECT_THROW(loadBenchReference(dir, "s", 4, 4), std::runtime_error);
  const BenchReference ref = loadBenchReference(dir, "s", 4, 2);
  EXPECT_EQ(ref.image.rgb.size(), 24u);
  EXPECT_TRUE(ref.mask.empty());
}

TEST(BenchReference, MaskMarksNonzeroPixelsHard) {
  const fs::path dir = freshDir("mask");
  writeExr(dir / "s.exr", Image::filled(2, 2, vec3(0.5f)), Overwrite::Yes);
  Image mask = Image::filled(2, 2);
  mask.set(1, 0, vec3(0.f, 0.f, 1.f));
  mask.set(0, 1, vec3(1.f));
  writeExr(dir / "s.mask.exr", mask, Overwrite::Yes);
  const BenchReference ref = loadBenchReference(dir, "s", 2, 2);
  EXPECT_EQ(ref.mask, (std::vector<unsigned char>{0, 1, 1, 0}));

  writeExr(dir / "s.mask.exr", Image::filled(1, 1), Overwrite::Yes);
  EXPECT_THROW(loadBenchReference(dir, "s", 2, 2), std::runtime_error);
}

TEST(BenchReference, PngMaskIsReadToo) {
  const fs::path dir = freshDir("pngmask");
  writeExr(dir / "s.exr", Image::filled(2, 1, vec3(0.5f)), Overwrite::Yes);
  DisplayImage mask{2, 1, {0, 0, 0, 255, 255, 255}, 0, 0};
  writeFileAtomically(dir / "s.mask.png", encodePng(mask), Overwrite::Yes);
  const BenchReference ref = loadBenchReference(dir, "s", 2, 1);
  EXPECT_EQ(ref.maskPath.filename(), "s.mask.png");
  EXPECT_EQ(ref.mask, (std::vector<unsigned char>{0, 1}));
}

}  // namespace
}  // namespace quartet

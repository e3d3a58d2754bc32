// The environment light: its mapping against the convention measured in Blender
// (assets/blender/README.md), its density against itself and the sphere, its reading of EXR and
// Radiance HDR files, and one clear error for every bad map. Monte Carlo checks use fixed seeds
// and 4 standard errors estimated from the samples themselves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "io/exr_io.h"
#include "sampling/rng.h"
#include "sampling/warp.h"
#include "scene/environment.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  // Per process: ctest runs each case (and its ASan copy) as its own process, concurrently.
  const fs::path dir =
      fs::temp_directory_path() / ("quartet-env-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A W × H map whose texel (x, y) is (x + 1, y + 1, 1) · scale, row 0 at the top.
fs::path writeIndexMap(const fs::path& dir, int w, int h, float scale = 1.f) {
  Image image = Image::filled(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.set(x, y, vec3(x + 1.f, y + 1.f, 1.f) * scale);
  const fs::path file = dir / "index.exr";
  writeExr(file, image, Overwrite::Yes);
  return file;
}

EnvironmentMap mapOf(const fs::path& file, float rotation = 0.f, float strength = 1.f) {
  EnvironmentSettings s;
  s.file = file;
  s.rotationDegrees = rotation;
  s.strength = strength;
  return EnvironmentMap(s);
}

vec3 fromSpherical(float theta, float psi) {
  return vec3(std::sin(theta) * std::cos(psi), std::cos(theta), std::sin(theta) * std::sin(psi));
}

TEST(EnvironmentMap, DirectionsLookUpBlendersTexels) {
  // assets/blender/README.md: u = 0.5 + atan2(Z, X)/2π, t = acos(Y)/π in glTF axes. On a 16 × 8
  // map a direction at a texel's centre reads that texel exactly (bilinear weights 1, 0).
  const fs::path dir = scratch("lookup");
  const EnvironmentMap map = mapOf(writeIndexMap(dir, 16, 8));
  auto centre = [](int x, int y) {
    const float u = (x + 0.5f) / 16.f, t = (y + 0.5f) / 8.f;
    return fromSpherical(kPi * t, 2.f * kPi * (u - 0.5f));
  };
  for (int y : {0, 3, 7})
    for (int x : {0, 5, 8, 15}) {
      const vec3 l = map.radiance(centre(x, y));
      EXPECT_NEAR(l.r, x + 1.f, 1e-3f) << x << "," << y;
      EXPECT_NEAR(l.g, y + 1.f, 1e-3f) << x << "," << y;
    }
  // +X is the middle of the image (columns 7 and 8 meet there), straight up the top row.
  EXPECT_NEAR(map.radiance(vec3(1, 0, 0)).r, 8.5f, 1e-3f);
  EXPECT_NEAR(map.radiance(vec3(0, 1, 0)).g, 1.f, 1e-3f);
  EXPECT_NEAR(map.radiance(vec3(0, -1, 0)).g, 8.f, 1e-3f);
  // +Z is three quarters across (u = 0.75: between columns 11 and 12), −Z a quarter.
  EXPECT_NEAR(map.radiance(vec3(0, 0, 1)).r, 12.5f, 1e-3f);
  EXPECT_NEAR(map.radiance(vec3(0, 0, -1)).r, 4.5f, 1e-3f);
}

TEST(EnvironmentMap, RotationTurnsTheMapAboutUp) {
  // Rotated by φ, direction d reads what the unrotated map has at R_y(φ) d.
  const fs::path dir = scratch("rotation");
  const fs::path file = writeIndexMap(dir, 32, 16);
  const EnvironmentMap plain = mapOf(file), turned = mapOf(file, 30.f);
  const float c = std::cos(glm::radians(30.f)), s = std::sin(glm::radians(30.f));
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const vec3 d = sampleUniformSphere(vec2(rng.uniform(), rng.uniform()));
    const vec3 r(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
    const vec3 a = turned.radiance(d), b = plain.radiance(r);
    EXPECT_NEAR(a.r, b.r, 1e-3f * (1.f + b.r));
    EXPECT_NEAR(a.g, b.g, 1e-3f * (1.f + b.g));
  }
}

TEST(EnvironmentMap, StrengthScalesAndTheIntegralIsTheSolidAngleSum) {
  EnvironmentSettings s;
  s.color = vec3(0.25f, 0.5f, 1.f);
  s.strength = 2.f;
  const EnvironmentMap map(s);
  EXPECT_NEAR(map.radiance(vec3(0.3f, 0.8f, 0.52f)).g, 1.f, 1e-6f);
  EXPECT_NEAR(map.meanRadiance().b, 2.f, 1e-5f);
  // ∫ L dω of a constant: 4π L (luminance).
  EXPECT_NEAR(map.luminanceIntegral(), 4.f * kPi * luminance(vec3(0.5f, 1.f, 2.f)), 1e-4f);
}

TEST(EnvironmentMap, SampledDensityIsThePdfAndIntegratesToOne) {
  // A map with a bright patch: sample() must return pdf(d) for its own d; E_uniform[p/(1/4π)]
  // = ∫ p dω = 1; and E_p[L/p] = ∫ L dω, the texel sum by solid angle.
  const fs::path dir = scratch("density");
  Image image = Image::filled(64, 32, vec3(0.1f));
  for (int y = 6; y < 10; ++y)
    for (int x = 40; x < 44; ++x) image.set(x, y, vec3(500.f, 300.f, 100.f));
  writeExr(dir / "patch.exr", image, Overwrite::Yes);
  const EnvironmentMap map = mapOf(dir / "patch.exr", 40.f);
  Rng rng(11);
  double sumP = 0, sumP2 = 0, sumL = 0, sumL2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    float pdf = 0.f;
    const vec3 d = map.sample(vec2(rng.uniform(), rng.uniform()), &pdf);
    ASSERT_GT(pdf, 0.f);
    ASSERT_NEAR(map.pdf(d), pdf, 2e-3f * pdf) << i;
    const double f = luminance(map.radiance(d)) / pdf;
    sumL += f, sumL2 += f * f;
    const vec3 w = sampleUniformSphere(vec2(rng.uniform(), rng.uniform()));
    const double q = map.pdf(w) * 4.0 * kPi;
    sumP += q, sumP2 += q * q;
  }
  const double meanP = sumP / n, seP = std::sqrt((sumP2 / n - meanP * meanP) / n);
  EXPECT_NEAR(meanP, 1.0, 4 * seP + 1e-3);
  const double meanL = sumL / n, seL = std::sqrt((sumL2 / n - meanL * meanL) / n);
  // The integral is of the texels (piecewise constant), the estimate of the bilinear lookup;
  // they differ by the patch's blurred rim, well under 1%.
  EXPECT_NEAR(meanL, map.luminanceIntegral(), 4 * seL + 0.01 * map.luminanceIntegral());
  // Importance sampling earns its keep: the bright patch (≈ 2% of the sphere) gets most samples.
  EXPECT_LT(seL / meanL, 0.01);
}

// A Radiance HDR file (uncompressed scanlines, which readers accept for any width).
void writeHdr(const fs::path& file, int w, int h, vec3 value) {
  std::ofstream out(file, std::ios::binary);
  out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " << h << " +X " << w << "\n";
  int e = 0;
  const float m = std::frexp(maxComponent(value), &e);
  const float scale = m * 256.f / maxComponent(value);
  for (int i = 0; i < w * h; ++i) {
    const unsigned char rgbe[4] = {
        static_cast<unsigned char>(value.r * scale), static_cast<unsigned char>(value.g * scale),
        static_cast<unsigned char>(value.b * scale), static_cast<unsigned char>(e + 128)};
    out.write(reinterpret_cast<const char*>(rgbe), 4);
  }
}

TEST(EnvironmentMap, ReadsRadianceHdr) {
  const fs::path dir = scratch("hdr");
  writeHdr(dir / "sky.hdr", 4, 2, vec3(2.f, 1.f, 0.5f));
  const EnvironmentMap map = mapOf(dir / "sky.hdr");
  EXPECT_EQ(map.width(), 4);
  EXPECT_EQ(map.height(), 2);
  const vec3 l = map.radiance(vec3(0.f, 0.6f, 0.8f));
  EXPECT_NEAR(l.r, 2.f, 0.02f);
  EXPECT_NEAR(l.g, 1.f, 0.02f);
  EXPECT_NEAR(l.b, 0.5f, 0.02f);
}

void expectSceneError(const EnvironmentSettings& s, const std::string& fileInMessage,
                      const std::string& problem) {
  try {
    EnvironmentMap map(s);
    ADD_FAILURE() << "no error for " << problem;
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(fileInMessage), std::string::npos) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(EnvironmentMap, BadMapsGetOneLineNamingTheFile) {
  const fs::path dir = scratch("bad");
  EnvironmentSettings s;
  s.file = dir / "missing.exr";
  expectSceneError(s, "missing.exr", "not found");
  std::ofstream(dir / "sky.png") << "png";
  s.file = dir / "sky.png";
  expectSceneError(s, "sky.png", "must be OpenEXR (.exr) or Radiance HDR (.hdr)");
  std::ofstream(dir / "garbage.exr") << "not an exr";
  s.file = dir / "garbage.exr";
  expectSceneError(s, "garbage.exr", "cannot read environment map");
  std::ofstream(dir / "garbage.hdr") << "not an hdr";
  s.file = dir / "garbage.hdr";
  expectSceneError(s, "garbage.hdr", "cannot read environment map (Radiance HDR)");
  Image nan = Image::filled(4, 2, vec3(1.f));
  nan.set(3, 1, vec3(std::nanf(""), 0.f, 0.f));
  writeExr(dir / "nan.exr", nan, Overwrite::Yes);
  s.file = dir / "nan.exr";
  expectSceneError(s, "nan.exr", "NaN, infinite or negative texel at (3, 1)");
  writeExr(dir / "black.exr", Image::filled(4, 2), Overwrite::Yes);
  s.file = dir / "black.exr";
  expectSceneError(s, "black.exr", "black everywhere");
  s.file = writeIndexMap(dir, 4, 2);
  s.strength = -1.f;
  expectSceneError(s, "index.exr", "strength must be a positive number");
  s.strength = 1.f;
  s.rotationDegrees = std::numeric_limits<float>::infinity();
  expectSceneError(s, "index.exr", "rotation must be a finite angle");
  EnvironmentSettings c;
  c.color = vec3(0.f);
  expectSceneError(c, "environment", "environment colour is black");
  c.color = vec3(1.f, -1.f, 0.f);
  expectSceneError(c, "environment", "three non-negative numbers");
}

}  // namespace
}  // namespace quartet

// The committed references (assets/references, made by tools/make_references.sh): one per shipped
// scene, at quartet-bench's default size, finite, with provenance whose numbers match the image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/exr_io.h"
#include "io/json_io.h"

namespace fs = std::filesystem;

namespace {

const fs::path kAssets = QUARTET_ASSETS_DIR;

std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kAssets / "scenes"))
    if (e.path().extension() == ".gltf") names.push_back(e.path().stem().string());
  return names;
}

double meanValue(const quartet::Image& image) {
  double sum = 0.0;
  for (float v : image.rgb) sum += v;
  return sum / double(image.rgb.size());
}

}  // namespace

TEST(References, EveryShippedSceneHasAFiniteReferenceWithProvenance) {
  const std::vector<std::string> scenes = shippedScenes();
  ASSERT_GE(scenes.size(), 5u);
  for (const std::string& name : scenes) {
    SCOPED_TRACE(name);
    const fs::path base = kAssets / "references" / name;
    const quartet::Image image = quartet::readExr(fs::path(base) += ".exr");
    EXPECT_EQ(image.width, 128);  // quartet-bench's default --width/--height
    EXPECT_EQ(image.height, 128);
    for (float v : image.rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0.f);
    const nlohmann::json j = quartet::readJson(fs::path(base) += ".json");
    EXPECT_EQ(j.at("scene").get<std::string>(), name + ".gltf");
    const std::string method = j.at("method").get<std::string>();
    EXPECT_TRUE(method == "pt" || method == "sppm" || method == "rapt") << method;
    EXPECT_EQ(j.at("droppedNonFinite").get<uint64_t>(), 0u);
    // The mean the provenance records is the image's (float sums vs double: 1e-5 relative).
    EXPECT_NEAR(j.at("meanValue").get<double>(), meanValue(image), 1e-5 * meanValue(image) + 1e-9);
    // A reference noisier than this makes the bench's comparisons meaningless (README.md).
    const double estimated = j.at("estimatedRelMse").get<double>();
    EXPECT_TRUE(std::isfinite(estimated) && estimated < 0.01) << estimated;
    EXPECT_NEAR(estimated, j.at("relMseBetweenHalves").get<double>() / 4.0, 1e-12);
  }
}

// door-ajar's reference is RAPT's (README.head.md): tight enough to judge 60-s runs (its own
// relMSE ≤ 0.0006), and its mean must agree with the unbiased path tracer's (door-ajar.pt.exr, kept
// for this). The path tracer's per-pixel relMSE 0.006 gives its mean a relative sigma of about
// sqrt(0.006) / 128 = 6e-4; the RAPT reference carries the light beyond 16 bounces that the
// path tracer's lacks, measured +0.8%. So the difference must lie in (0, 2%): a photon
// reference biased by a wrong kernel or normalization by more than a percent fails.
TEST(References, DoorAjarReferenceIsTightAndAgreesWithThePathTracer) {
  const nlohmann::json j = quartet::readJson(kAssets / "references" / "door-ajar.json");
  EXPECT_LE(j.at("estimatedRelMse").get<double>(), 0.0006);
  const double rapt = meanValue(quartet::readExr(kAssets / "references" / "door-ajar.exr"));
  const double pt = meanValue(quartet::readExr(kAssets / "references" / "door-ajar.pt.exr"));
  EXPECT_GT(rapt / pt - 1.0, 0.0);
  EXPECT_LT(rapt / pt - 1.0, 0.02);
}

// The furnace's exact radiance is 2 everywhere (rho 0.5, Le 1). Its estimated per-pixel relMSE
// (~1e-4) gives a per-pixel standard deviation of about 2 * 1e-2; the mean over 128² pixels
// then has sigma ~1.6e-4, so 1e-3 is six sigma and catches a biased reference.
TEST(References, FurnaceReferenceIsTheAnalyticRadiance) {
  const quartet::Image image = quartet::readExr(kAssets / "references" / "furnace.exr");
  EXPECT_NEAR(meanValue(image), 2.0, 1e-3);
}

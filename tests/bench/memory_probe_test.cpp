#include "bench/memory_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <stdexcept>

namespace quartet {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no exception";
}

bool has(const std::vector<std::string>& args, const std::string& a) {
  return std::find(args.begin(), args.end(), a) != args.end();
}

TEST(PeakRssJson, ReadsTheByteCount) {
  EXPECT_EQ(
      peakRssFromRenderJson(R"({"memory": {"peakRssBytes": 123456789012}, "x": 1})", "a.json"),
      123456789012u);
}

TEST(PeakRssJson, EveryBadSidecarNamesItsFile) {
  for (const char* text :
       {"{not json", "[1, 2]", R"({"timings": {}})", R"({"memory": 5})", R"({"memory": {}})",
        R"({"memory": {"peakRssBytes": -1}})", R"({"memory": {"peakRssBytes": 1.5}})",
        R"({"memory": {"peakRssBytes": "12"}})"}) {
    const std::string e = errorOf([&] { peakRssFromRenderJson(text, "out/run.json"); });
    EXPECT_EQ(e.rfind("out/run.json: ", 0), 0u) << text << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// The scene's size and load time from quartet-render's "geometry" and timings.loadPhases (the
// bench's scale rows); a sidecar without them gives zeros rather than an error.
TEST(SceneLoadJson, ReadsStoredDrawnInstancesAndTheLoadPhases) {
  const SceneLoadFacts f = sceneLoadFromRenderJson(
      R"({"geometry": {"storedTriangles": 2020480, "drawnTriangles": 22480000, "instances": 1000},
          "timings": {"loadPhases": {"parse": 0.25, "geometry": 0.5, "BVH": 0.75}}})");
  EXPECT_EQ(f.storedTriangles, 2020480u);
  EXPECT_EQ(f.drawnTriangles, 22480000u);
  EXPECT_EQ(f.instances, 1000u);
  EXPECT_DOUBLE_EQ(f.loadSeconds, 1.5);
  const SceneLoadFacts none = sceneLoadFromRenderJson(R"({"memory": {"peakRssBytes": 1}})");
  EXPECT_EQ(none.drawnTriangles, 0u);
  EXPECT_EQ(sceneLoadFromRenderJson("{not json").loadSeconds, 0.0);
}

TEST(MemoryRunArguments, BudgetAndOptionsFollowTheMethod) {
  MemoryRunSettings s;
  s.renderExecutable = "/opt/q/quartet-render";
  s.scene = "scenes/box.gltf";
  s.settings.method = "fourchain";
  s.settings.photon.width = 512;
  s.settings.photon.height = 256;
  s.settings.photon.threads = 2;
  s.settings.photon.photonsPerIteration = 5000;
  s.outPrefix = "/tmp/x/fourchain-512";
  std::vector<std::string> a = memoryRunArguments(s);
  ASSERT_GE(a.size(), 2u);
  EXPECT_EQ(a[0], "/opt/q/quartet-render");
  EXPECT_EQ(a[1], "scenes/box.gltf");
  const auto after = [&](const std::string& flag) {
    const auto it = std::find(a.begin(), a.end(), flag);
    return it == a.end() || it + 1 == a.end() ? std::string("missing") : *(it + 1);
  };
  EXPECT_EQ(after("--method"), "fourchain");
  EXPECT_EQ(after("--iterations"), "1");
  EXPECT_EQ(after("--width"), "512");
  EXPECT_EQ(after("--height"), "256");
  EXPECT_EQ(after("--threads"), "2");
  EXPECT_EQ(after("--photons"), "5000");
  // Every setting the run passes, by its declared flag: what the bench's runs render.
  EXPECT_EQ(after("--max-depth"), std::to_string(kDefaultMaxDepth));
  EXPECT_EQ(after("--seed-candidates"), "100000");
  for (std::string_view key : kMemoryRunSettings)
    EXPECT_TRUE(has(a, std::string(findSetting(key)->flag))) << key;
  EXPECT_EQ(after("--out"), "/tmp/x/fourchain-512");
  EXPECT_TRUE(has(a, "--overwrite"));
  EXPECT_FALSE(has(a, "--spp"));

  s.settings.method = "pt";
  a = memoryRunArguments(s);
  EXPECT_EQ(after("--spp"), "1");
  EXPECT_FALSE(has(a, "--iterations"));
  EXPECT_FALSE(has(a, "--photons"));
  EXPECT_FALSE(has(a, "--seed-candidates"));
  EXPECT_EQ(after("--method"), "pt");
}

TEST(MeasurePeakRss, AFailedChildIsOneLineNamingTheRun) {
  const fs::path dir = fs::temp_directory_path() / "quartet-bench-test-memory";
  fs::remove_all(dir);
  fs::create_directories(dir);
  MemoryRunSettings s;
  s.renderExecutable = "/bin/false";
  s.settings.method = "sppm";
  s.settings.photon.width = s.settings.photon.height = 64;
  s.outPrefix = dir / "run";
  const std::string failed = errorOf([&] { measurePeakRss(s); });
  EXPECT_NE(failed.find("sppm at 64x64: exit 1"), std::string::npos) << failed;

  s.renderExecutable = dir / "no-such-renderer";
  const std::string missing = errorOf([&] { measurePeakRss(s); });
  EXPECT_NE(missing.find("no-such-renderer"), std::string::npos) << missing;
}

TEST(SiblingExecutable, FindsItselfAndNamesWhatIsMissing) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  EXPECT_EQ(siblingExecutable(self.filename().string()), self);
  const std::string e = errorOf([] { siblingExecutable("quartet-no-such-tool"); });
  EXPECT_NE(e.find((self.parent_path() / "quartet-no-such-tool").string()), std::string::npos) << e;
}

}  // namespace
}  // namespace quartet

// Watching a load: the phases arrive in order with a rising fraction, the scene records their
// times, and a cancel stops the loader and the BVH build with LoadCancelled.
#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <vector>

#include "gltf_builder.h"
#include "scene/embree_bvh.h"

namespace quartet {
namespace {

test::GltfBuilder repeatedQuads() {
  test::GltfBuilder b = test::litBuilder();
  const int quad = b.addQuadMesh();
  for (int i = 0; i < 200; ++i) b.addNode({{"mesh", quad}, {"translation", {i, 0, 0}}});
  b.addNode({{"mesh", b.addQuadMesh()}, {"scale", {300, 1, 1}}});  // drawn once: baked
  test::rootsAll(b);
  return b;
}

struct Recorder {
  std::mutex mutex;  // the BVH phase reports from Embree's build threads
  std::vector<std::string> phases;
  std::vector<double> fractions;
  LoadProgress progress() {
    LoadProgress p;
    p.report = [this](const char* phase, double fraction) {
      std::lock_guard lock(mutex);
      if (phases.empty() || phases.back() != phase) phases.push_back(phase);
      fractions.push_back(fraction);
    };
    return p;
  }
};

TEST(LoadProgress, PhasesArriveInOrderWithARisingFraction) {
  const std::string path =
      repeatedQuads().writeGltf(test::scratchDir("load-phases") + "/scene.gltf");
  Recorder r;
  const LoadProgress progress = r.progress();
  const Scene scene = loadGltfScene(path, {}, GeometryLayout::Instanced, &progress);
  const EmbreeBvh bvh(scene, &progress);
  const std::vector<std::string> expected = {"read",     "parse",  "materials and textures",
                                             "geometry", "lights", "BVH"};
  EXPECT_EQ(r.phases, expected);
  for (size_t i = 1; i < r.fractions.size(); ++i)
    EXPECT_GE(r.fractions[i], r.fractions[i - 1] - 1e-12) << "report " << i;
  EXPECT_GE(r.fractions.front(), 0.0);
  EXPECT_LE(r.fractions.back(), 1.0 + 1e-12);
  ASSERT_EQ(scene.loadPhases.size(), 5u);
  for (size_t i = 0; i < scene.loadPhases.size(); ++i) {
    EXPECT_EQ(scene.loadPhases[i].name, expected[i]);
    EXPECT_GE(scene.loadPhases[i].seconds, 0.0);
  }
  EXPECT_GT(bvh.buildSeconds(), 0.0);
  EXPECT_NE(describeLoadPhases(scene.loadPhases).find("geometry "), std::string::npos);
}

TEST(LoadProgress, ACancelStopsTheLoaderAndTheBvhBuild) {
  const std::string path =
      repeatedQuads().writeGltf(test::scratchDir("load-cancel") + "/scene.gltf");
  std::atomic<bool> cancel{false};
  LoadProgress progress;
  progress.cancel = &cancel;
  progress.report = [&](const char* phase, double) {
    if (std::string(phase) == "geometry") cancel = true;
  };
  EXPECT_THROW(loadGltfScene(path, {}, GeometryLayout::Instanced, &progress), LoadCancelled);

  cancel = false;
  progress.report = nullptr;
  const Scene scene = loadGltfScene(path, {}, GeometryLayout::Instanced, &progress);
  cancel = true;  // set before the build: its commits stop and nothing leaks (the ASan copy)
  EXPECT_THROW(EmbreeBvh(scene, &progress), LoadCancelled);
}

}  // namespace
}  // namespace quartet

// Timings of one iteration's camera pass and grid build at 256×256 on the Cornell box with 1
// and 2 threads (printed and recorded as test properties), plus the grid's sanity on real
// measurement points: every photon-sized query inside a disc finds its point.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

#include "../camera/point_record.h"
#include "gather/hash_grid.h"
#include "gather/photon_gather.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace quartet {
namespace {

double medianSeconds(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(PassTiming, CornellBox256) {
  Scene scene = loadGltfScene(std::string(QUARTET_ASSETS_DIR) + "/scenes/cornell-box.gltf");
  EmbreeBvh bvh(scene);
  const Camera camera = selectCamera(scene, "", nullptr);
  CameraPassSettings settings;
  settings.width = settings.height = 256;
  settings.maxDepth = 16;
  settings.footprints = true;
  for (int threads : {1, 2}) {
    tbb::task_arena arena(threads);
    MeasurementPoints mp;
    HashGrid grid;
    std::vector<double> pass, build;
    for (int i = 0; i < 5; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      traceCameraPass(scene, bvh, camera, settings, i, arena, &mp);
      auto t1 = std::chrono::steady_clock::now();
      setKeyRadii(&mp, mp.footprintRadii(), arena);  // r_0 with s0 = 1
      auto t2 = std::chrono::steady_clock::now();
      grid.build(mp, arena);
      auto t3 = std::chrono::steady_clock::now();
      pass.push_back(std::chrono::duration<double>(t1 - t0).count());
      build.push_back(std::chrono::duration<double>(t3 - t2).count());
      // A thin ring of pixels looks past the box's front edges (camera_pass_test.cpp).
      ASSERT_EQ(mp.counters.valid + mp.counters.escaped, 256u * 256u);
      ASSERT_GT(mp.counters.valid, 256u * 256u * 3 / 4);
      ASSERT_EQ(grid.stats().points, mp.counters.valid);
    }
    const double p = medianSeconds(pass), b = medianSeconds(build);
    std::cout << "[timing] threads " << threads << ": camera pass " << p * 1e3 << " ms, grid build "
              << b * 1e3 << " ms (cell " << grid.stats().cellSize << ", " << grid.stats().insertions
              << " insertions, table " << grid.stats().tableSize << ")\n";
    RecordProperty("camera_pass_ms_" + std::to_string(threads), std::to_string(p * 1e3));
    RecordProperty("grid_build_ms_" + std::to_string(threads), std::to_string(b * 1e3));

    // A photon at each point itself (on its surface, from the camera's side) hits it.
    for (size_t j = 0; j < mp.size(); j += 97) {
      const test::PointRecord m = test::pointRecord(mp, j);
      if (!m.valid) continue;
      bool found = false;
      forEachHit(grid, mp, m.p, mp.keys[j].facingNormal, 1, settings.maxDepth,
                 [&](uint32_t i) { found = found || i == j; });
      ASSERT_TRUE(found) << j;
    }
  }
}

}  // namespace
}  // namespace quartet

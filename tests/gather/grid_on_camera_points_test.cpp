// The hash grid on real measurement points (the Cornell box at 256×256, 1 and 2 threads, five
// iterations of jittered camera passes): every valid point is inserted, and a photon at a point's
// own position, from the camera's side, finds that point. Timings belong to the bench
// (quartet-bench's cost table has the camera pass and the grid build per light path).
#include <gtest/gtest.h>

#include <string>

#include "../camera/point_record.h"
#include "gather/hash_grid.h"
#include "gather/photon_gather.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace quartet {
namespace {

TEST(GridOnCameraPoints, EveryPointIsInsertedAndFoundAtItsOwnPosition) {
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
    for (int i = 0; i < 5; ++i) {
      traceCameraPass(scene, bvh, camera, settings, i, arena, &mp);
      setKeyRadii(&mp, mp.footprintRadii(), arena);  // r_0 with s0 = 1
      grid.build(mp, arena);
      // A thin ring of pixels looks past the box's front edges (camera_pass_test.cpp).
      ASSERT_EQ(mp.counters.valid + mp.counters.escaped, 256u * 256u);
      ASSERT_GT(mp.counters.valid, 256u * 256u * 3 / 4);
      ASSERT_EQ(grid.stats().points, mp.counters.valid);
    }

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

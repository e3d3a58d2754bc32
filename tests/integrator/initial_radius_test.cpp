// The automatic initial radius (integrator/initial_radius.h): the probe's scale follows the
// photon density, stays within its bounds, and no point's disc reaches past a surface that rises
// beside it.
#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <algorithm>
#include <string>

#include "../camera/point_record.h"
#include "camera/measurement_points.h"
#include "integrator/initial_radius.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace quartet {
namespace {

struct Fixture {
  Scene scene = loadGltfScene(std::string(QUARTET_ASSETS_DIR) + "/scenes/cornell-box.gltf");
  EmbreeBvh bvh{scene};
  Camera camera = selectCamera(scene, "", nullptr);
  tbb::task_arena arena{2};
  MeasurementPoints points;
  Fixture() {
    CameraPassSettings cs;
    cs.width = cs.height = 32;
    cs.footprints = true;
    traceCameraPass(scene, bvh, camera, cs, 0, arena, &points);
  }
  InitialRadiusProbe probe(uint64_t paths) {
    return probeInitialRadius(scene, bvh, &points, paths, 2, kDefaultMaxDepth,
                              kDefaultPhotonsPerPoint, 1, arena);
  }
};

TEST(InitialRadius, ScaleGrowsAsPhotonsPerIterationFall) {
  Fixture f;
  const InitialRadiusProbe many = f.probe(100000), few = f.probe(2000);
  EXPECT_GT(many.medianPhotons, 0.0);
  // The median point's expected count per iteration scales with M: 50× fewer light paths per
  // iteration, 50× fewer photons (up to the probe's own noise: 2000 paths are few).
  EXPECT_GT(many.medianPhotons, 10.0 * few.medianPhotons);
  EXPECT_GE(few.scale, many.scale);
  EXPECT_GT(few.scale, kMinRadiusScale);
  for (const auto* p : {&many, &few}) {
    EXPECT_GE(p->scale, kMinRadiusScale);
    EXPECT_LE(p->scale, kMaxRadiusScale);
  }
}

TEST(InitialRadius, EveryDiscStaysWithinItsBoundsAndItsClearance) {
  Fixture f;
  const InitialRadiusProbe p = f.probe(2000);
  const auto clearance = tangentClearance(f.bvh, f.points, p.scale, f.arena);
  size_t capped = 0, valid = 0;
  for (size_t j = 0; j < f.points.size(); ++j) {
    const test::PointRecord m = test::pointRecord(f.points, j);
    if (!m.valid) {
      EXPECT_EQ(p.radius[j], 0.f);
      continue;
    }
    ++valid;
    const float fp = m.footprint;
    EXPECT_GE(p.radius[j], kMinClearanceScale * fp * (1 - 1e-6f)) << j;
    EXPECT_LE(p.radius[j], p.scale * fp * (1 + 1e-6f)) << j;
    EXPECT_LE(p.radius[j], std::max(kMinClearanceScale * fp, clearance[j]) * (1 + 1e-6f)) << j;
    capped += clearance[j] < p.scale * fp;
  }
  // The Cornell box's walls meet in corners and edges that the camera sees: some points must
  // have been capped, and most not.
  EXPECT_GT(capped, 0u);
  EXPECT_LT(capped, valid / 2);
}

TEST(InitialRadius, ThreadCountChangesNoPhotonCount) {
  // The probe's paths are split into the same 32 streams on one, two or three threads, taken by
  // whichever thread is free; its result is integer photon counts, so it is exactly the same.
  Fixture f;
  const InitialRadiusProbe two = f.probe(6000);
  for (int threads : {1, 3}) {
    tbb::task_arena arena(threads);
    const InitialRadiusProbe p = probeInitialRadius(
        f.scene, f.bvh, &f.points, 6000, 2, kDefaultMaxDepth, kDefaultPhotonsPerPoint, 1, arena);
    EXPECT_GT(p.medianPhotons, 0.0);
    EXPECT_EQ(p.medianPhotons, two.medianPhotons) << threads;
    EXPECT_EQ(p.scale, two.scale) << threads;
    ASSERT_EQ(p.radius.size(), two.radius.size());
    EXPECT_TRUE(std::equal(p.radius.begin(), p.radius.end(), two.radius.begin())) << threads;
  }
}

}  // namespace
}  // namespace quartet

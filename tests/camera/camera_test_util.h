#pragma once
// Shared helpers of the camera-pass tests: scenes, a one-off pass, and an independent tracer
// of delta chains for finite-difference checks of the ray differentials.
#include <tbb/task_arena.h>

#include <string>

#include "camera/measurement_points.h"
#include "material/bsdf_world.h"
#include "point_record.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"

namespace quartet::test {

inline std::string asset(const char* name) {
  return std::string(QUARTET_ASSETS_DIR) + "/scenes/" + name;
}

struct LoadedScene {
  Scene scene;
  EmbreeBvh bvh;
  Camera camera;
  explicit LoadedScene(const char* name)
      : scene(loadGltfScene(asset(name))), bvh(scene), camera(selectCamera(scene, "", nullptr)) {}
  const std::string& materialName(const SurfaceHit& h) const {
    return scene.materials[h.material].name;
  }
  const std::string& materialName(const PointRecord& m) const {
    return scene.materials[m.material].name;
  }
};

inline MeasurementPoints runPass(const LoadedScene& s, const CameraPassSettings& settings,
                                 uint64_t iteration, int threads = 2) {
  tbb::task_arena arena(threads);
  MeasurementPoints mp;
  traceCameraPass(s.scene, s.bvh, s.camera, settings, iteration, arena, &mp);
  return mp;
}

// End of a camera ray's delta chain, traced without the camera pass's code: glass always
// refracts (uLobe near 1 picks transmission unless Fresnel reflection is total).
struct DeltaChainEnd {
  bool ok = false;
  SurfaceHit hit;
  int deltaDepth = 0;
};

inline DeltaChainEnd traceDeltaChain(const LoadedScene& s, vec2 film, float aspect,
                                     int maxDelta = 8) {
  DeltaChainEnd end;
  Ray ray = s.camera.generateRay(film, aspect);
  for (int depth = 0; depth <= maxDelta; ++depth) {
    RayHit rh;
    if (!s.bvh.intersect(ray, &rh)) return end;
    const SurfaceHit hit = makeSurfaceHit(s.scene, ray, rh);
    const BsdfParams bsdf = resolveBsdf(s.scene.materials[hit.material], s.scene.textures, hit.uv0,
                                        hit.uv1, hit.vertexColor);
    if (!bsdfIsDeltaOnly(bsdf)) {
      end = {true, hit, depth};
      return end;
    }
    BsdfWorldSample bs;
    if (!bsdfSampleWorld(bsdf, hit, -ray.d, 0.99999f, vec2(0.5f), TransportMode::Radiance, &bs))
      return end;
    ray = spawnRay(hit, bs.wi);
  }
  return end;
}

}  // namespace quartet::test

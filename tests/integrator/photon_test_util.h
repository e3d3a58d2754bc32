#pragma once
// Shared set-up for the photon-method tests: a loaded scene with its BVH and camera, and runs of
// a method over independent seeds. MCMC images are correlated within a run (and SPPM pixels
// share photons), so statistical checks compare the spread of whole-run results across seeds.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "metrics/error_metrics.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace quartet::test {

struct LoadedScene {
  Scene scene;
  std::unique_ptr<EmbreeBvh> bvh;
  Camera camera;
  explicit LoadedScene(const std::string& name)
      : scene(loadGltfScene(std::string(QUARTET_ASSETS_DIR) + "/scenes/" + name)),
        bvh(std::make_unique<EmbreeBvh>(scene)),
        camera(selectCamera(scene, "", nullptr)) {}
  // A scene file anywhere, its repeated meshes stored as `layout` says.
  LoadedScene(const std::string& path, GeometryLayout layout)
      : scene(loadGltfScene(path, {}, layout)),
        bvh(std::make_unique<EmbreeBvh>(scene)),
        camera(selectCamera(scene, "", nullptr)) {}
};

// The Cornell box, loaded once per test process.
inline const LoadedScene& cornellBox() {
  static LoadedScene ls("cornell-box.gltf");
  return ls;
}

inline double imageMean(const std::vector<float>& rgb) {
  double s = 0;
  for (float v : rgb) s += v;
  return s / rgb.size();
}

struct Spread {
  double mean = 0, stdErr = 0;
  std::vector<double> values;
};
inline Spread spreadOf(std::vector<double> v) {
  Spread s;
  double sum = 0, sum2 = 0;
  for (double x : v) sum += x, sum2 += x * x;
  const double n = static_cast<double>(v.size());
  s.mean = sum / n;
  s.stdErr = std::sqrt(std::max(0.0, (sum2 / n - s.mean * s.mean) / (n - 1)));
  s.values = std::move(v);
  return s;
}

inline std::vector<float> renderPhotons(const LoadedScene& ls, const std::string& method,
                                        const PhotonSettings& s, int iterations) {
  PhotonIntegrator integrator(ls.scene, *ls.bvh, ls.camera, method, s);
  for (int i = 0; i < iterations; ++i) integrator.runIteration();
  return integrator.radiance();
}

inline std::vector<float> renderReference(const LoadedScene& ls, int width, int height, int spp,
                                          int maxDepth = 16) {
  PathTracerSettings s;
  s.width = width;
  s.height = height;
  s.maxDepth = maxDepth;
  s.seed = 4242;
  PathTracer pt(ls.scene, *ls.bvh, ls.camera, s);
  for (int i = 0; i < spp; ++i) pt.renderPass();
  return pt.film().meanRgb();
}

}  // namespace quartet::test

#pragma once
// Reference path tracer: unidirectional, next-event estimation combined with BSDF sampling by
// the power heuristic (Veach 1997 §9.2), Russian roulette. It makes reference images and anchors
// tests; it is not the product. Renders in passes of one sample per pixel over 16×16 tiles; the
// random stream of a sample depends only on (seed, pixel, pass), so an image is identical for a
// seed whatever the thread count.
#include <cstdint>
#include <memory>
#include <vector>

#include "film/accumulation_film.h"
#include "integrator/progressive_integrator.h"
#include "sampling/path_depth.h"
#include "scene/camera.h"
#include "scene/embree_bvh.h"
#include "scene/scene.h"

namespace quartet {

struct PathTracerSettings {
  int width = 256;
  int height = 256;
  int maxDepth =
      kDefaultMaxDepth;   // scattering events between camera and light; 1 = direct light only
  int rouletteDepth = 3;  // Russian roulette from this many bounces on
  uint64_t seed = 1;
  int threads = 0;  // 0: all hardware threads
  // Benchmarks only: run the kernel compiled for every effect, to measure what the
  // per-scene specialization saves.
  bool genericKernel = false;
};

struct PathTracerStats {
  uint64_t samples = 0;           // camera paths traced
  uint64_t rays = 0;              // closest-hit queries
  uint64_t shadowRays = 0;        // occlusion queries
  uint64_t droppedNonFinite = 0;  // NaN/inf or negative sample values kept off the film
  double seconds = 0.0;           // wall time spent in renderPass
};

// The "stats" of PREFIX.json and of a snapshot's sidecar.
nlohmann::json toJson(const PathTracerStats& s, uint64_t samplesPerPixel);

class PathTracer : public ProgressiveIntegrator {
 public:
  PathTracer(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
             const PathTracerSettings& settings);
  ~PathTracer() override;

  void renderPass();  // one more sample per pixel
  bool step(const IterationControl*) override {
    renderPass();
    return true;
  }
  ProgressiveStats progressiveStats() const override;
  nlohmann::json statsJson() const override { return toJson(stats_, film_.samplesPerPixel()); }
  std::vector<float> radiance() const override { return film_.meanRgb(); }
  std::vector<float> sampleCounts() const override;
  const AccumulationFilm& film() const { return film_; }
  const PathTracerStats& stats() const { return stats_; }
  const PathTracerSettings& settings() const { return settings_; }

 private:
  struct Impl;
  const Scene& scene_;
  const EmbreeBvh& bvh_;
  Camera camera_;
  PathTracerSettings settings_;
  AccumulationFilm film_;
  PathTracerStats stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quartet

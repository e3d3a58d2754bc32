#pragma once
// One progressive renderer behind every headless loop (quartet-render, quartet-reference, the
// benchmarks), whatever the method: a step is a path-tracer pass (one sample per pixel) or a
// photon iteration (method.md §2), cancellable between light-pass rounds.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "sampling/path_depth.h"

namespace quartet {

struct RunSettings {
  std::string method = "sppm";  // "pt" or a photon method (photon_methods.h)
  int width = 128, height = 128;
  int maxDepth = kDefaultMaxDepth;
  int threads = 0;  // 0: all cores
  uint64_t seed = 1;
  uint64_t photons = 100000;  // light paths per iteration (photon methods)
  int seedCandidates = 100000;
};

class ProgressiveRun {
 public:
  // Throws std::runtime_error (one line) when the method is unknown or its settings cannot run.
  ProgressiveRun(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                 const RunSettings& settings);
  // Every photon setting; method "pt" takes the image size, depth, seed and threads from it.
  ProgressiveRun(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                 const std::string& method, const PhotonSettings& settings);

  // False when control->cancel stopped a photon iteration: the image stays that of the steps
  // completed before, and no further step may run. A path-tracer pass is never cut.
  bool step(const IterationControl* control = nullptr) {
    if (tracer_) {
      tracer_->renderPass();
      return true;
    }
    return photons_->runIteration(control);
  }
  const PathTracer* pathTracer() const { return tracer_.get(); }
  const PhotonIntegrator* photonIntegrator() const { return photons_.get(); }
  bool isPathTracer() const { return tracer_ != nullptr; }
  uint64_t iterations() const;
  // Light sub-paths of a photon method, camera paths (samples) of the path tracer.
  uint64_t paths() const;
  std::vector<float> image() const;
  // After the last step: frees a photon integrator's per-iteration buffers before the images
  // are made and written (PhotonIntegrator::releaseWorkingMemory); a later step reallocates.
  void releaseWorkingMemory() {
    if (photons_) photons_->releaseWorkingMemory();
  }
  // A photon method's photon term alone (with next-event direct light: the indirect light);
  // empty for the path tracer.
  std::vector<float> photonImage() const;

 private:
  std::unique_ptr<PathTracer> tracer_;
  std::unique_ptr<PhotonIntegrator> photons_;
};

}  // namespace quartet

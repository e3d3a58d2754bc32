#include "bench/progressive_run.h"

#include <stdexcept>

namespace quartet {

ProgressiveRun::ProgressiveRun(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                               const RunSettings& s) {
  if (s.method == "pt") {
    PathTracerSettings ps;
    ps.width = s.width;
    ps.height = s.height;
    ps.maxDepth = s.maxDepth;
    ps.seed = s.seed;
    ps.threads = s.threads;
    tracer_ = std::make_unique<PathTracer>(scene, bvh, camera, ps);
    return;
  }
  if (!findPhotonMethod(s.method)) throw std::runtime_error("unknown method '" + s.method + "'");
  PhotonSettings ps;
  ps.method = s.method;
  ps.width = s.width;
  ps.height = s.height;
  ps.seed = s.seed;
  ps.threads = s.threads;
  ps.maxDepth = s.maxDepth;
  ps.photonsPerIteration = s.photons;
  ps.seedCandidates = s.seedCandidates;
  if (std::string problem = validatePhotonSettings(ps); !problem.empty())
    throw std::runtime_error(problem);
  photons_ = std::make_unique<PhotonIntegrator>(scene, bvh, camera, ps);
}

uint64_t ProgressiveRun::iterations() const {
  return tracer_ ? tracer_->film().samplesPerPixel() : photons_->stats().iterations;
}

uint64_t ProgressiveRun::paths() const {
  return tracer_ ? tracer_->stats().samples : photons_->stats().lightPaths;
}

std::vector<float> ProgressiveRun::photonImage() const {
  return tracer_ ? std::vector<float>{} : photons_->film().photonRadiance();
}

std::vector<float> ProgressiveRun::image() const {
  return tracer_ ? tracer_->film().meanRgb() : photons_->radiance();
}

}  // namespace quartet

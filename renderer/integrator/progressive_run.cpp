#include "integrator/progressive_run.h"

#include <stdexcept>

namespace quartet {

namespace {
PhotonSettings photonSettingsOf(const RunSettings& s) {
  PhotonSettings ps;
  ps.width = s.width;
  ps.height = s.height;
  ps.seed = s.seed;
  ps.threads = s.threads;
  ps.maxDepth = s.maxDepth;
  ps.photonsPerIteration = s.photons;
  ps.seedCandidates = s.seedCandidates;
  ps.chainImages = false;  // the benches read the estimate only
  return ps;
}
}  // namespace

ProgressiveRun::ProgressiveRun(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                               const RunSettings& s)
    : ProgressiveRun(scene, bvh, camera, s.method, photonSettingsOf(s)) {}

ProgressiveRun::ProgressiveRun(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                               const std::string& method, const PhotonSettings& settings) {
  if (method == "pt") {
    PathTracerSettings ps;
    ps.width = settings.width;
    ps.height = settings.height;
    ps.maxDepth = settings.maxDepth;
    ps.seed = settings.seed;
    ps.threads = settings.threads;
    tracer_ = std::make_unique<PathTracer>(scene, bvh, camera, ps);
    return;
  }
  if (!findPhotonMethod(method)) throw std::runtime_error("unknown method '" + method + "'");
  PhotonSettings ps = settings;
  ps.method = method;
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

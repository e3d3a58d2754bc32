#include "integrator/progressive_integrator.h"

#include <stdexcept>

#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "integrator/render_methods.h"
#include "integrator/shared_settings.h"

namespace quartet {
namespace {

// The settings every method shares (session/setting_table.h declares them once, on
// PhotonSettings); the rest of PathTracerSettings keeps its defaults.
PathTracerSettings pathTracerSettingsOf(const PhotonSettings& s) {
  PathTracerSettings pt;
  copyImageSettings(s, pt);
  pt.threads = s.threads;
  return pt;
}

}  // namespace

std::unique_ptr<ProgressiveIntegrator> makeIntegrator(const Scene& scene, const EmbreeBvh& bvh,
                                                      const Camera& camera, std::string_view method,
                                                      const PhotonSettings& settings) {
  const RenderMethod* m = findRenderMethod(method);
  if (!m) throw std::runtime_error("unknown method '" + std::string(method) + "'");
  if (m->pathTracer())
    return std::make_unique<PathTracer>(scene, bvh, camera, pathTracerSettingsOf(settings));
  if (std::string problem = validatePhotonSettings(settings); !problem.empty())
    throw std::runtime_error(problem);
  return std::make_unique<PhotonIntegrator>(scene, bvh, camera, m->name, settings);
}

}  // namespace quartet

#include "session/stats_snapshot.h"

namespace quartet {

nlohmann::json statsJson(const StatsSnapshot& s) {
  nlohmann::json j =
      s.settings.pathTracer() ? toJson(s.pathTracer, s.iterations) : toJson(s.photon);
  j["session"] = {{"iterations", s.iterations},
                  {"elapsedSeconds", s.elapsedSeconds},
                  {"pathsPerSecond", s.lightPathsPerSecond},
                  {"integratorGeneration", s.integratorGeneration},
                  {"runningEstimate", s.running},
                  {"directOnly", s.directOnly},
                  {"probing", s.probing},
                  {"seeding", s.seeding},
                  {"inFlight", s.inFlight},
                  {"firstImageSeconds", s.firstImageSeconds},
                  {"sceneGeneration", s.sceneGeneration},
                  {"appliedEdits",
                   {{"display", s.appliedEdits[0]},
                    {"proposal", s.appliedEdits[1]},
                    {"estimator", s.appliedEdits[2]},
                    {"scene", s.appliedEdits[3]}}}};
  if (!s.history.error.empty()) {
    const ErrorSample& e = s.history.error.back();
    j["session"]["reference"] = {{"path", s.referencePath}, {"relMse", e.relMse}, {"rmse", e.rmse}};
  }
  return j;
}

nlohmann::json displayJson(const DisplaySettings& d) {
  static constexpr const char* kModes[] = {"color", "false-color", "difference", "relative-error"};
  return {{"exposure", d.exposureStops},
          {"tonemap", std::string(toneCurveName(d.curve))},
          {"mode", kModes[static_cast<int>(d.mode)]},
          {"falseColorStops", {d.falseColorMinStops, d.falseColorMaxStops}},
          // What the window showed; the snapshot's images are always the estimate.
          {"chainView",
           d.chainView >= 0 && d.chainView < kChainCount ? kChainNames[d.chainView] : "estimate"}};
}

}  // namespace quartet

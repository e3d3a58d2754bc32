#include "integrator/photon_stats.h"

#include <cstdio>

#include "integrator/photon_methods.h"

namespace quartet {

nlohmann::json toJson(const PhotonStats& s) {
  using nlohmann::json;
  json chains = json::array();
  std::vector<int> enabled;
  for (int c = 0; c < kChainCount; ++c) {
    const ChainReport& r = s.chains[c];
    if (!r.enabled) continue;
    enabled.push_back(c);
    auto rate = [](uint64_t a, uint64_t n) { return n ? double(a) / double(n) : 0.0; };
    chains.push_back({{"name", kChainNames[c]},
                      {"target", kChainTargets[c]},
                      {"samplesIteration", r.samplesIteration},
                      {"samplesTotal", r.samplesTotal},
                      {"acceptanceIteration", rate(r.acceptsIteration, r.proposalsIteration)},
                      {"acceptanceOverall", rate(r.acceptsTotal, r.proposalsTotal)},
                      {"staleSteps", r.staleSteps},
                      {"mutationSize", r.mutationSize},
                      {"normalization", r.normalization},
                      {"normalizationHistory", r.normalizationHistory},
                      {"splatWeight", r.splatWeight},
                      {"splatsTotal", r.splatsTotal},
                      // JSON has no infinity: an empty range is written as [0, 0].
                      {"misWeightMin", r.misWeightMin <= r.misWeightMax ? r.misWeightMin : 0.0},
                      {"misWeightMax", r.misWeightMin <= r.misWeightMax ? r.misWeightMax : 0.0},
                      {"misWeightsOutOfRange", r.misWeightsOutOfRange}});
  }
  json exchanges = json::array();
  for (size_t i = 0; i + 1 < enabled.size(); ++i) {
    const ExchangeReport& r = s.exchanges[i];
    char pair[16];  // snprintf: GCC 12 warns falsely (-Wrestrict) on chained std::string +
    std::snprintf(pair, sizeof pair, "L%d-L%d", enabled[i], enabled[i + 1]);
    exchanges.push_back({{"pair", pair},
                         {"attemptsIteration", r.attemptsIteration},
                         {"acceptsIteration", r.acceptsIteration},
                         {"attemptsTotal", r.attemptsTotal},
                         {"acceptsTotal", r.acceptsTotal}});
  }
  auto phase = [](const PhaseSeconds& p) {
    return json{{"cameraPass", p.cameraPass},
                {"gridBuild", p.gridBuild},
                {"chainSetup", p.chainSetup},
                {"lightPass", p.lightPass},
                {"filmUpdate", p.filmUpdate}};
  };
  return {{"method", s.method},
          {"iterations", s.iterations},
          {"elapsedSeconds", s.elapsedSeconds},
          {"lightPaths", s.lightPaths},
          {"deposits", s.deposits},
          {"rays",
           {{"lightPass", s.lightPassRays},
            {"camera", s.cameraRays},
            {"cameraShadow", s.cameraShadowRays}}},
          {"uniformPaths", s.uniformPaths},
          {"visibleFraction", s.visibleFraction},
          {"visiblePathFound", s.visiblePathFound},
          {"validPoints", s.validPoints},
          {"meanRadius", s.meanRadius},
          {"radiusScale", s.radiusScale},
          {"radiusScaleAutomatic", s.radiusScaleAutomatic},
          {"probeMedianPhotons", s.probeMedianPhotons},
          {"directSamples", s.directSamples},
          {"droppedNonFinite", s.droppedNonFinite},
          {"chains", chains},
          {"exchanges", exchanges},
          {"secondsPerPhaseLastIteration", phase(s.phaseIteration)},
          {"secondsPerPhaseTotal", phase(s.phaseTotal)},
          {"grid",
           {{"levels", s.grid.levels},
            {"topLevel", s.grid.topLevel},
            {"cellSize", s.grid.cellSize},
            {"insertionsPerPoint", s.grid.insertionsPerPoint},
            {"tableBuckets", s.grid.tableBuckets}}}};
}

}  // namespace quartet

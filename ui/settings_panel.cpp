// Settings: every chain and estimator setting, applied live by tier, the tier shown beside each
// control. Drags and text fields post their edit when released, so one drag is one reset.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

#include "panels.h"

namespace quartet::ui {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The environment (scene/environment.h): a map file or a constant colour, strength and rotation.
// Each change re-lights the loaded scene (scene tier, without reading the glTF again).
void drawEnvironmentControls(RenderSession& session, UiState& ui) {
  EnvironmentSettings& e = ui.settings.environment;
  auto post = [&](const std::string& what) {
    const EnvironmentSettings value = e;
    postSetting(session, EditTier::Scene, what,
                [value](SessionSettings& t) { t.environment = value; });
  };
  ImGui::InputText("map (.exr, .hdr)", &ui.environmentPathInput);
  tierLabel(EditTier::Scene);
  if (ImGui::Button("Load map") && !ui.environmentPathInput.empty()) {
    e.file = ui.environmentPathInput;
    post("environment map " + ui.environmentPathInput);
  }
  ImGui::SameLine();
  if (ImGui::Button("None")) {
    e = EnvironmentSettings{};
    post("no environment");
  }
  ImGui::SameLine();
  ImGui::TextDisabled("or drop an .exr/.hdr on the window");
  bool constant = e.file.empty() && e.color.has_value();
  vec3 color = e.color.value_or(vec3(1.f));
  if (ImGui::Checkbox("constant colour", &constant)) {
    if (constant) {
      e.file.clear();
      e.color = color;
    } else {
      e.color.reset();
    }
    post(constant ? "constant environment" : "no constant environment");
  }
  if (constant) {
    ImGui::SameLine();
    if (ImGui::ColorEdit3("##sky", &color.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR))
      e.color = color;
    if (ImGui::IsItemDeactivatedAfterEdit()) post("environment colour");
  }
  if (!e.enabled()) return ImGui::TextDisabled("(no environment: the scene's own lights only)");
  ImGui::DragFloat("strength", &e.strength, 0.01f, 1e-4f, 1e6f, "%.4g",
                   ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit()) post("environment strength = " + number(e.strength));
  tierLabel(EditTier::Scene);
  ImGui::DragFloat("rotation (deg)", &e.rotationDegrees, 0.5f, -360.f, 360.f, "%.1f");
  if (ImGui::IsItemDeactivatedAfterEdit())
    post("environment rotation = " + number(e.rotationDegrees));
  tierLabel(EditTier::Scene);
}

}  // namespace

void drawSettingsPanel(RenderSession& session, UiState& ui) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(screen.x - 548, 672), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(540, std::max(200.f, screen.y - 680)), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Settings", &ui.panels.settings)) return ImGui::End();
  SessionSettings& s = ui.settings;
  PhotonSettings& p = s.photon;
  auto post = [&](EditTier tier, const std::string& what) {
    const SessionSettings value = s;
    // Each control sends the whole settings block it edits; later edits of other fields are
    // applied on top in queue order, so nothing posted earlier is lost.
    session.post(makeEdit(tier, what, [value](SessionSettings& target, DisplaySettings&) {
      const std::string scene = target.scenePath, camera = target.cameraSpec,
                        folder = target.snapshotFolder;
      const EnvironmentSettings environment = target.environment;
      const uint64_t bi = target.budgetIterations, ai = target.autosaveIterations;
      const double bs = target.budgetSeconds, as = target.autosaveSeconds;
      target = value;
      target.scenePath = scene, target.cameraSpec = camera, target.snapshotFolder = folder;
      target.environment = environment;
      target.budgetIterations = bi, target.budgetSeconds = bs, target.autosaveIterations = ai,
      target.autosaveSeconds = as;
    }));
  };
  auto released = [] { return ImGui::IsItemDeactivatedAfterEdit(); };

  if (ImGui::CollapsingHeader("Proposal (Metropolis chains)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::DragFloat("target acceptance", &p.targetAcceptance, 0.002f, 0.01f, 0.99f, "%.3f");
    if (released()) post(EditTier::Proposal, "target acceptance = " + number(p.targetAcceptance));
    tierLabel(EditTier::Proposal);
    ImGui::DragFloatRange2("mutation min/max", &p.minMutation, &p.maxMutation, 1e-4f, 1e-5f, 1.f,
                           "%.4g", "%.4g", ImGuiSliderFlags_Logarithmic);
    if (released())
      post(EditTier::Proposal,
           "mutation bounds = " + number(p.minMutation) + ".." + number(p.maxMutation));
    tierLabel(EditTier::Proposal);
    int m = int(std::min<uint64_t>(p.photonsPerIteration, 1u << 30));
    if (ImGui::DragInt("light paths M", &m, 1000.f, 1, 1 << 30))
      p.photonsPerIteration = uint64_t(std::max(m, 1));
    if (released()) post(EditTier::Proposal, "M = " + std::to_string(p.photonsPerIteration));
    tierLabel(EditTier::Proposal);
    ImGui::DragInt("exchange every rounds", &p.exchangeInterval, 0.2f, 1, 1000000);
    if (released())
      post(EditTier::Proposal, "exchange interval = " + std::to_string(p.exchangeInterval));
    tierLabel(EditTier::Proposal);
  }
  if (ImGui::CollapsingHeader("Estimator", ImGuiTreeNodeFlags_DefaultOpen)) {
    float alpha = float(p.alpha);
    if (ImGui::DragFloat("radius alpha", &alpha, 0.005f, 0.01f, 0.99f, "%.3f")) p.alpha = alpha;
    if (released()) post(EditTier::Estimator, "alpha = " + number(p.alpha));
    tierLabel(EditTier::Estimator);
    // 0 = chosen by the uniform probe (renderer/integrator/initial_radius.h).
    ImGui::DragFloat("initial radius scale", &p.radiusScale, 0.01f, 0.f, 100.f,
                     p.radiusScale > 0.f ? "%.3g" : "auto");
    if (released()) post(EditTier::Estimator, "radius scale = " + number(p.radiusScale));
    tierLabel(EditTier::Estimator);
    ImGui::DragFloat("initial mutation", &p.initialMutation, 1e-3f, 1e-5f, 1.f, "%.4g");
    if (released()) post(EditTier::Estimator, "initial mutation = " + number(p.initialMutation));
    tierLabel(EditTier::Estimator);
    ImGui::DragInt("burn-in", &p.burnIn, 1.f, 0, 100000);
    if (released()) post(EditTier::Estimator, "burn-in = " + std::to_string(p.burnIn));
    tierLabel(EditTier::Estimator);
    ImGui::DragInt("max depth", &p.maxDepth, 0.2f, 1, 1024);
    if (released()) post(EditTier::Estimator, "max depth = " + std::to_string(p.maxDepth));
    tierLabel(EditTier::Estimator);
    int seed = int(p.seed & 0x7fffffff);
    if (ImGui::DragInt("seed", &seed, 1.f, 0, 0x7fffffff)) p.seed = uint64_t(seed);
    if (released()) post(EditTier::Estimator, "seed = " + std::to_string(p.seed));
    tierLabel(EditTier::Estimator);
    int direct = p.direct == DirectLight::NextEvent ? 0 : 1;
    static const char* kDirect[] = {"next-event estimation", "photons"};
    if (ImGui::Combo("direct light", &direct, kDirect, 2)) {
      p.direct = direct == 0 ? DirectLight::NextEvent : DirectLight::Photons;
      post(EditTier::Estimator, std::string("direct light = ") + kDirect[direct]);
    }
    tierLabel(EditTier::Estimator);
    int mis = !p.mis                            ? 0
              : *p.mis == MisHeuristic::Power   ? 1
              : *p.mis == MisHeuristic::Balance ? 2
                                                : 3;
    static const char* kMis[] = {"method default", "power", "balance", "off"};
    if (ImGui::Combo("chain MIS", &mis, kMis, 4)) {
      if (mis == 0) p.mis.reset();
      if (mis == 1) p.mis = MisHeuristic::Power;
      if (mis == 2) p.mis = MisHeuristic::Balance;
      if (mis == 3) p.mis = MisHeuristic::Off;
      post(EditTier::Estimator, std::string("chain MIS = ") + kMis[mis]);
    }
    tierLabel(EditTier::Estimator);
    if (ImGui::Checkbox("lazy splat", &p.lazySplat))
      post(EditTier::Estimator, p.lazySplat ? "lazy splat on" : "lazy splat off");
    tierLabel(EditTier::Estimator);
    ImGui::DragFloat("epsilon S", &p.epsilonS, 1e-5f, 1e-8f, 1.f, "%.3g",
                     ImGuiSliderFlags_Logarithmic);
    if (released()) post(EditTier::Estimator, "epsilon S = " + number(p.epsilonS));
    tierLabel(EditTier::Estimator);
    ImGui::DragFloat("epsilon D", &p.epsilonD, 1e-5f, 1e-8f, 1.f, "%.3g",
                     ImGuiSliderFlags_Logarithmic);
    if (released()) post(EditTier::Estimator, "epsilon D = " + number(p.epsilonD));
    tierLabel(EditTier::Estimator);
    ImGui::DragInt("seed candidates", &p.seedCandidates, 100.f, 1, 10000000);
    if (released())
      post(EditTier::Estimator, "seed candidates = " + std::to_string(p.seedCandidates));
    tierLabel(EditTier::Estimator);
    ImGui::DragInt("threads (0 = all)", &p.threads, 0.1f, 0, 1024);
    if (released()) post(EditTier::Estimator, "threads = " + std::to_string(p.threads));
    tierLabel(EditTier::Estimator);
  }
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
    int size[2] = {p.width, p.height};
    ImGui::DragInt2("resolution", size, 2.f, 1, 16384);
    p.width = size[0], p.height = size[1];
    if (released())
      post(EditTier::Scene,
           "resolution = " + std::to_string(p.width) + "x" + std::to_string(p.height));
    tierLabel(EditTier::Scene);
    ImGui::InputText("camera", &s.cameraSpec);
    if (released()) {
      const std::string camera = s.cameraSpec;
      postSetting(session, EditTier::Scene, "camera = '" + camera + "'",
                  [camera](SessionSettings& t) { t.cameraSpec = camera; });
    }
    tierLabel(EditTier::Scene);
    ImGui::InputText("scene", &ui.scenePathInput);
    tierLabel(EditTier::Scene);
    if (ImGui::Button("Open")) {
      const std::string path = ui.scenePathInput;
      s.scenePath = path;
      postSetting(session, EditTier::Scene, "open " + path,
                  [path](SessionSettings& t) { t.scenePath = path; });
    }
    ImGui::SameLine();
    if (ImGui::Button("Reload")) {
      SessionEdit reload = makeEdit(EditTier::Scene, "reload", nullptr);
      reload.reloadScene = true;
      session.post(std::move(reload));
    }
    ImGui::SameLine();
    ImGui::TextDisabled("or drop a .gltf on the window");
  }
  if (ImGui::CollapsingHeader("Environment light", ImGuiTreeNodeFlags_DefaultOpen))
    drawEnvironmentControls(session, ui);
  ImGui::End();
}

}  // namespace quartet::ui

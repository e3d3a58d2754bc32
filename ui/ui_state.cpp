#include "ui_state.h"

#include <imgui.h>

namespace quartet::ui {

UiState makeUiState(const SessionSettings& settings, const DisplaySettings& display) {
  UiState ui;
  ui.settings = settings;
  ui.display = display;
  ui.postedDisplay = display;
  ui.scenePathInput = settings.scenePath;
  ui.environmentPathInput = settings.environment.file.string();
  ui.snapshotFolderInput = settings.snapshotFolder;
  return ui;
}

void syncDisplaySettings(RenderSession& session, UiState& ui) {
  const DisplaySettings& d = ui.display;
  const DisplaySettings& p = ui.postedDisplay;
  if (d.exposureStops == p.exposureStops && d.curve == p.curve && d.mode == p.mode &&
      d.falseColorMinStops == p.falseColorMinStops &&
      d.falseColorMaxStops == p.falseColorMaxStops && d.chainView == p.chainView)
    return;
  // The render thread reads the chain view when it publishes, not when it drains the queue.
  if (d.chainView != p.chainView) session.setChainView(d.chainView);
  session.post(makeEdit(EditTier::Display, "",
                        [d](SessionSettings&, DisplaySettings& target) { target = d; }));
  ui.postedDisplay = d;
}

void syncAppliedSettings(const RenderSession& session, UiState& ui) {
  const uint64_t version = session.appliedSettingsVersion();
  if (version == ui.appliedSettingsVersion || session.editsPending() || ImGui::IsAnyItemActive())
    return;
  ui.settings = session.appliedSettings();
  ui.appliedSettingsVersion = version;
}

void tierLabel(EditTier tier) {
  static const ImVec4 kColours[kEditTierCount] = {{0.55f, 0.8f, 0.55f, 1.f},
                                                  {0.55f, 0.75f, 0.95f, 1.f},
                                                  {0.95f, 0.75f, 0.4f, 1.f},
                                                  {0.95f, 0.5f, 0.45f, 1.f}};
  ImGui::SameLine();
  ImGui::TextColored(kColours[static_cast<int>(tier)], "[%s]",
                     std::string(editTierName(tier)).c_str());
  if (ImGui::IsItemHovered()) {
    static const char* kMeaning[kEditTierCount] = {
        "display: applied by the GUI at once, the estimate is untouched",
        "proposal: applied for the next iteration (for now with a reset: the integrator has no "
        "live setter)",
        "estimator: resets the film and the chains",
        "scene: rebuilds the session (camera, scene, resolution)"};
    ImGui::SetTooltip("%s", kMeaning[static_cast<int>(tier)]);
  }
}

}  // namespace quartet::ui

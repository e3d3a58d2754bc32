#include <imgui.h>

#include "panels.h"

namespace quartet::ui {

void drawAllPanels(RenderSession& session, UiState& ui) {
  syncAppliedSettings(session, ui);
  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("Windows")) {
      PanelVisibility& p = ui.panels;
      ImGui::MenuItem("Render", nullptr, &p.render);
      ImGui::MenuItem("Display", nullptr, &p.display);
      ImGui::MenuItem("Chains", nullptr, &p.chains);
      ImGui::MenuItem("Swaps", nullptr, &p.swaps);
      ImGui::MenuItem("Settings", nullptr, &p.settings);
      ImGui::MenuItem("Convergence", nullptr, &p.convergence);
      ImGui::MenuItem("Snapshot", nullptr, &p.snapshot);
      ImGui::MenuItem("Log", nullptr, &p.log);
      ImGui::EndMenu();
    }
    ImGui::TextDisabled(
        "Space pause  R reset  F false colour  +/- exposure  Ctrl+S snapshot  Esc quit (cancel a "
        "load)");
    ImGui::EndMainMenuBar();
  }
  if (ui.panels.render) drawRenderPanel(session, ui);
  if (ui.panels.display) drawDisplayPanel(session, ui);
  if (ui.panels.chains) drawChainsPanel(ui);
  if (ui.panels.swaps) drawSwapsPanel(ui);
  if (ui.panels.settings) drawSettingsPanel(session, ui);
  if (ui.panels.convergence) drawConvergencePanel(session, ui);
  if (ui.panels.snapshot) drawSnapshotPanel(session, ui);
  if (ui.panels.log) drawLogPanel(session, ui);
  drawLoadPanel(session);
  syncDisplaySettings(session, ui);
}

}  // namespace quartet::ui

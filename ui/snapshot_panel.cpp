// Snapshot: save now (Ctrl+S) into a chosen folder; autosave every N seconds or iterations.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "panels.h"

namespace quartet::ui {

void drawSnapshotPanel(RenderSession& session, UiState& ui) {
  ImGui::SetNextWindowPos(ImVec2(356, 440), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 180), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Snapshot", &ui.panels.snapshot)) return ImGui::End();
  ImGui::InputText("folder", &ui.snapshotFolderInput);
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    const std::string folder = ui.snapshotFolderInput;
    postSetting(session, EditTier::Display, "snapshot folder = " + folder,
                [folder](SessionSettings& s) { s.snapshotFolder = folder; });
  }
  if (ImGui::Button("Save now (Ctrl+S)")) session.requestSnapshot();
  ImGui::SameLine();
  ImGui::Text("%llu written", static_cast<unsigned long long>(session.snapshotsWritten()));
  ImGui::TextDisabled("EXR + tone-mapped PNG + JSON, time-stamped, written atomically");
  float seconds = float(ui.settings.autosaveSeconds);
  ImGui::DragFloat("autosave every s", &seconds, 1.f, 0.f, 86400.f, "%.0f");
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    ui.settings.autosaveSeconds = std::max(0.f, seconds);
    const double v = ui.settings.autosaveSeconds;
    postSetting(session, EditTier::Display, "autosave every " + std::to_string(int(v)) + " s",
                [v](SessionSettings& s) { s.autosaveSeconds = v; });
  } else {
    ui.settings.autosaveSeconds = seconds;
  }
  int iterations = int(std::min<uint64_t>(ui.settings.autosaveIterations, 1u << 30));
  ImGui::DragInt("autosave every iterations", &iterations, 1.f, 0, 1 << 30);
  ui.settings.autosaveIterations = uint64_t(std::max(iterations, 0));
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    const uint64_t v = ui.settings.autosaveIterations;
    postSetting(session, EditTier::Display, "autosave every " + std::to_string(v) + " iterations",
                [v](SessionSettings& s) { s.autosaveIterations = v; });
  }
  ImGui::TextDisabled("0 = off; the Log says where each file went");
  ImGui::End();
}

}  // namespace quartet::ui

// Snapshot: save now (Ctrl+S) into a chosen folder; autosave every N seconds or iterations.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <string>

#include "panels.h"
#include "session/setting_table.h"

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
  // Labels, help and lower bounds from the settings table (session/setting_table.h), so the
  // panel, the command line and the snapshot JSON describe the same settings.
  const SettingSpec& secondsSpec = *findSetting("autosaveSeconds");
  const SettingSpec& iterationsSpec = *findSetting("autosaveIterations");
  float seconds = float(ui.settings.autosaveSeconds);
  ImGui::DragFloat(std::string(secondsSpec.label).c_str(), &seconds, 1.f, 0.f, 0.f, "%.0f");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(secondsSpec.help).c_str());
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    ui.settings.autosaveSeconds = std::max(double(seconds), secondsSpec.min);
    const double v = ui.settings.autosaveSeconds;
    postSetting(session, EditTier::Display, "autosave every " + std::to_string(int(v)) + " s",
                [v](SessionSettings& s) { s.autosaveSeconds = v; });
  } else {
    ui.settings.autosaveSeconds = seconds;
  }
  int iterations = int(std::min<uint64_t>(ui.settings.autosaveIterations, 1u << 30));
  ImGui::DragInt(std::string(iterationsSpec.label).c_str(), &iterations, 1.f, 0, 1 << 30);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(iterationsSpec.help).c_str());
  ui.settings.autosaveIterations = uint64_t(std::max(double(iterations), iterationsSpec.min));
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    const uint64_t v = ui.settings.autosaveIterations;
    postSetting(session, EditTier::Display, "autosave every " + std::to_string(v) + " iterations",
                [v](SessionSettings& s) { s.autosaveIterations = v; });
  }
  ImGui::TextDisabled("0 = off; the Log says where each file went");
  ImGui::End();
}

}  // namespace quartet::ui

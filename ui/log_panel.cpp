// Log: what the session reported (loads, edits, snapshots, warnings), newest at the bottom.
#include <imgui.h>

#include <algorithm>

#include "panels.h"

namespace quartet::ui {

void drawLogPanel(RenderSession& session, UiState& ui) {
  const size_t before = ui.log.size();
  ui.logCursor = session.log().linesAfter(ui.logCursor, &ui.log);
  if (ui.log.size() > SessionLog::kCapacity)
    ui.log.erase(ui.log.begin(), ui.log.end() - SessionLog::kCapacity);
  if (ui.log.size() != before) ui.scrollLogToBottom = true;

  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  // Below Render and Display in the left column, clear of the image.
  ImGui::SetNextWindowPos(ImVec2(8, 564), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(
      ImVec2(std::min(340.f, screen.x * 0.3f), std::max(120.f, screen.y - 572)),
      ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Log", &ui.panels.log)) return ImGui::End();
  if (ImGui::SmallButton("Clear")) ui.log.clear();
  ImGui::BeginChild("lines", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::PushTextWrapPos(0.f);
  for (const LogLine& line : ui.log) {
    const ImVec4 colour = line.level == LogLevel::Error     ? ImVec4(1.f, 0.45f, 0.4f, 1.f)
                          : line.level == LogLevel::Warning ? ImVec4(1.f, 0.75f, 0.35f, 1.f)
                                                            : ImVec4(0.85f, 0.85f, 0.85f, 1.f);
    ImGui::TextColored(colour, "%7.1fs  %s", line.seconds, line.text.c_str());
  }
  ImGui::PopTextWrapPos();
  if (ui.scrollLogToBottom) ImGui::SetScrollHereY(1.f);
  ui.scrollLogToBottom = false;
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace quartet::ui

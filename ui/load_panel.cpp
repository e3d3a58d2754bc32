#include <imgui.h>

#include <cstdio>

#include "panels.h"

namespace quartet::ui {

// While a scene loads: its phase and a progress bar over the whole load (parse, textures,
// geometry, BVH), centred over the image; Esc cancels (viewer_window.cpp).
void drawLoadPanel(const RenderSession& session) {
  const RenderSession::LoadStatus load = session.loadStatus();
  if (!load.loading) return;
  const ImGuiViewport* view = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(
      ImVec2(view->WorkPos.x + 0.5f * view->WorkSize.x, view->WorkPos.y + 0.5f * view->WorkSize.y),
      ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(420.f, 0.f));
  ImGui::Begin(
      "Loading", nullptr,
      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextWrapped("%s", load.scene.c_str());
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s  %.0f%%", load.phase.c_str(), 100.0 * load.fraction);
  ImGui::ProgressBar(static_cast<float>(load.fraction), ImVec2(-1.f, 0.f), overlay);
  ImGui::TextDisabled("%.1f s   Esc cancels", load.seconds);
  ImGui::End();
}

}  // namespace quartet::ui

// Convergence: load a reference EXR; relMSE and RMSE against it over render time, live.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <vector>

#include "panels.h"
#include "plot_util.h"

namespace quartet::ui {

void drawConvergencePanel(RenderSession& session, UiState& ui) {
  ImGui::SetNextWindowPos(ImVec2(356, 28), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 300), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Convergence", &ui.panels.convergence)) return ImGui::End();
  ImGui::InputText("reference .exr", &ui.referencePathInput);
  if (ImGui::Button("Load")) session.requestReference(ui.referencePathInput);
  ImGui::SameLine();
  if (ImGui::Button("Unload")) session.requestReference("");
  const SessionFrame* f = ui.frame.get();
  if (!f || f->stats.referencePath.empty()) {
    ImGui::TextDisabled("no reference loaded (render one with quartet-render --method pt)");
    return ImGui::End();
  }
  ImGui::TextWrapped("reference: %s", f->stats.referencePath.c_str());
  const std::vector<ErrorSample>& e = f->stats.history.error;
  if (e.empty()) {
    ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1),
                       "no metrics: the reference's size differs from the render's");
    return ImGui::End();
  }
  ImGui::Text("relMSE %.4g   RMSE %.4g   at %.1fs, iteration %llu", e.back().relMse, e.back().rmse,
              e.back().seconds, static_cast<unsigned long long>(e.back().iteration));
  // log10 of the errors, so a power-law decay shows as a line.
  std::vector<float> rel, rms;
  for (const ErrorSample& s : e) {
    rel.push_back(float(std::log10(std::max(s.relMse, 1e-30))));
    rms.push_back(float(std::log10(std::max(s.rmse, 1e-30))));
  }
  ImGui::TextDisabled("log10 relMSE over time");
  plotSeries("##relmse", rel, 80.f, "%.2f");
  ImGui::TextDisabled("log10 RMSE over time");
  plotSeries("##rmse", rms, 80.f, "%.2f");
  ImGui::TextDisabled("from %.1fs to %.1fs", e.front().seconds, e.back().seconds);
  ImGui::End();
}

}  // namespace quartet::ui

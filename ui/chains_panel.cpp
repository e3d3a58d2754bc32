// Chains: one row per chain (target, N_c, acceptance now and overall, mutation size, b_c) and
// plots of b_c and acceptance over iterations.
#include <imgui.h>

#include <string>

#include "panels.h"
#include "plot_util.h"

namespace quartet::ui {

void drawChainsPanel(UiState& ui) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(screen.x - 548, 28), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(540, 330), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Chains", &ui.panels.chains)) return ImGui::End();
  const SessionFrame* f = ui.frame.get();
  if (!f || f->stats.settings.pathTracer()) {
    ImGui::TextDisabled(f ? "the path tracer runs no chains"
                          : "waiting for the first iteration...");
    return ImGui::End();
  }
  const PhotonStats& st = f->stats.photon;
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("chains", 7, flags)) {
    for (const char* h : {"chain", "target", "N_c total", "acc now", "acc all", "mutation", "b_c"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (int c = 0; c < kChainCount; ++c) {
      const ChainReport& r = st.chains[c];
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      if (r.enabled)
        ImGui::TextUnformatted(kChainNames[c]);
      else
        ImGui::TextDisabled("%s (off)", kChainNames[c]);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(kChainTargets[c]);
      if (!r.enabled) continue;
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%.3g", double(r.samplesTotal));
      ImGui::TableSetColumnIndex(3);
      ImGui::Text("%.3f", r.proposalsIteration
                              ? double(r.acceptsIteration) / double(r.proposalsIteration)
                              : 0.0);
      ImGui::TableSetColumnIndex(4);
      ImGui::Text("%.3f",
                  r.proposalsTotal ? double(r.acceptsTotal) / double(r.proposalsTotal) : 0.0);
      ImGui::TableSetColumnIndex(5);
      ImGui::Text("%.3g", r.mutationSize);
      ImGui::TableSetColumnIndex(6);
      if (r.normalization > 0.0)
        ImGui::Text("%.4g", r.normalization);
      else
        ImGui::TextDisabled("unknown");
    }
    ImGui::EndTable();
  }
  ImGui::Text("visible fraction %.4g   mean radius %.3g   deposits %.3g", st.visibleFraction,
              st.meanRadius, double(st.deposits));
  ImGui::Text("initial radius %.3g x footprint (%s)   NEE samples per point %d", st.radiusScale,
              st.radiusScaleAutomatic ? "probe" : "set", st.directSamples);
  const StatsHistory& h = f->stats.history;
  for (int c = 0; c < kChainCount; ++c) {
    if (!st.chains[c].enabled) continue;
    const std::string label = std::string(kChainNames[c]);
    if (ImGui::TreeNodeEx(label.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
      if (c > 0) {
        ImGui::TextDisabled("b_c over iterations");
        plotSeries(("##b" + label).c_str(), h.normalization[c], 40.f, "%.4g");
      }
      ImGui::TextDisabled("acceptance over iterations");
      plotSeries(("##a" + label).c_str(), h.acceptance[c], 40.f, "%.3f");
      ImGui::TreePop();
    }
  }
  if (h.stride > 1)
    ImGui::TextDisabled("plots: one point per %llu iterations",
                        static_cast<unsigned long long>(h.stride));
  ImGui::End();
}

}  // namespace quartet::ui

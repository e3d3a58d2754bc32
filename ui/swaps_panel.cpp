// Swaps: per neighbouring pair of enabled chains, attempts, accepts and rate, this iteration and
// overall, with the rate plotted over iterations.
#include <imgui.h>

#include <string>
#include <vector>

#include "panels.h"
#include "plot_util.h"

namespace quartet::ui {

void drawSwapsPanel(UiState& ui) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(screen.x - 548, 366), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(540, 300), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Swaps", &ui.panels.swaps)) return ImGui::End();
  const SessionFrame* f = ui.frame.get();
  if (!f || f->stats.settings.pathTracer()) {
    ImGui::TextDisabled(f ? "the path tracer runs no chains"
                          : "waiting for the first iteration...");
    return ImGui::End();
  }
  const PhotonStats& st = f->stats.photon;
  // Exchanges pair each enabled chain with the next enabled one (photon_stats.h).
  std::vector<int> enabled;
  for (int c = 0; c < kChainCount; ++c)
    if (st.chains[c].enabled) enabled.push_back(c);
  const int pairs = int(enabled.size()) - 1;
  if (pairs <= 0) {
    ImGui::TextDisabled("one chain: no replica exchange");
    return ImGui::End();
  }
  auto rate = [](uint64_t a, uint64_t n) { return n ? double(a) / double(n) : 0.0; };
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("swaps", 7, flags)) {
    for (const char* h :
         {"pair", "tries now", "acc now", "rate now", "tries all", "acc all", "rate all"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (int p = 0; p < pairs; ++p) {
      const ExchangeReport& r = st.exchanges[p];
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("L%d-L%d", enabled[p], enabled[p + 1]);
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%llu", static_cast<unsigned long long>(r.attemptsIteration));
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%llu", static_cast<unsigned long long>(r.acceptsIteration));
      ImGui::TableSetColumnIndex(3);
      ImGui::Text("%.3f", rate(r.acceptsIteration, r.attemptsIteration));
      ImGui::TableSetColumnIndex(4);
      ImGui::Text("%.3g", double(r.attemptsTotal));
      ImGui::TableSetColumnIndex(5);
      ImGui::Text("%.3g", double(r.acceptsTotal));
      ImGui::TableSetColumnIndex(6);
      ImGui::Text("%.3f", rate(r.acceptsTotal, r.attemptsTotal));
    }
    ImGui::EndTable();
  }
  for (int p = 0; p < pairs; ++p) {
    ImGui::TextDisabled("L%d-L%d swap rate over iterations", enabled[p], enabled[p + 1]);
    plotSeries(("##swap" + std::to_string(p)).c_str(), f->stats.history.swapRate[p], 44.f, "%.3f");
  }
  ImGui::End();
}

}  // namespace quartet::ui

// Render: method, play/pause, reset, step, progress, rates, budget.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "integrator/render_methods.h"
#include "panels.h"

namespace quartet::ui {
namespace {

// "pt" and every photon method, in the table's order.
std::vector<std::string> methodNames() {
  std::vector<std::string> names;
  for (const RenderMethod& m : kRenderMethods) names.emplace_back(m.name);
  return names;
}

std::string formatDuration(double seconds) {
  char text[32];
  if (seconds < 60.0)
    std::snprintf(text, sizeof text, "%.1fs", seconds);
  else if (seconds < 3600.0)
    std::snprintf(text, sizeof text, "%dm%02ds", int(seconds) / 60, int(seconds) % 60);
  else
    std::snprintf(text, sizeof text, "%dh%02dm", int(seconds) / 3600, int(seconds) / 60 % 60);
  return text;
}

}  // namespace

void drawRenderPanel(RenderSession& session, UiState& ui) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8, 28), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(340.f, screen.x * 0.3f), 250), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Render", &ui.panels.render)) return ImGui::End();

  static const std::vector<std::string> names = methodNames();
  int current = int(std::find(names.begin(), names.end(), ui.settings.method) - names.begin());
  if (ImGui::BeginCombo("method", ui.settings.method.c_str())) {
    for (int i = 0; i < int(names.size()); ++i) {
      if (ImGui::Selectable(names[i].c_str(), i == current) && i != current) {
        ui.settings.method = names[i];
        const std::string m = names[i];
        postSetting(session, EditTier::Estimator, "method = " + m,
                    [m](SessionSettings& s) { s.method = m; });
      }
    }
    ImGui::EndCombo();
  }
  tierLabel(EditTier::Estimator);

  const bool paused = session.paused();
  if (ImGui::Button(paused ? "Play" : "Pause")) session.setPaused(!paused);
  ImGui::SameLine();
  if (ImGui::Button("Reset")) session.post(makeEdit(EditTier::Estimator, "reset", nullptr));
  ImGui::SameLine();
  if (ImGui::Button("Step")) session.requestStep();

  const SessionFrame* f = ui.frame.get();
  if (!f) {
    ImGui::TextDisabled("waiting for the first iteration...");
  } else {
    const StatsSnapshot& s = f->stats;
    const bool pt = s.settings.pathTracer();
    ImGui::Text("%s %llu   elapsed %s   last %.0f ms", pt ? "spp" : "iteration",
                static_cast<unsigned long long>(s.iterations),
                formatDuration(s.elapsedSeconds).c_str(), s.iterationSeconds * 1e3);
    ImGui::Text("%.3g %s/s   %dx%d", s.lightPathsPerSecond, pt ? "samples" : "light paths",
                f->image.width, f->image.height);
    if (s.probing)
      ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1),
                         "first iteration: radius probe %.0f%% (its photons shown)",
                         100.0 * s.inFlight);
    else if (s.seeding)
      ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1),
                         "first iteration: seeding the chains (uniform photons shown)");
    else if (s.directOnly && s.inFlight < 1.0)
      ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1), "first camera pass %.0f%% (direct light)",
                         100.0 * s.inFlight);
    else if (s.directOnly)
      ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1), "direct light only: first iteration running");
    else if (s.running)
      ImGui::TextColored(ImVec4(0.6f, 0.8f, 1, 1),
                         "iteration %llu in flight: %.0f%% (running estimate)",
                         static_cast<unsigned long long>(s.iterations + 1), 100.0 * s.inFlight);
    if (!pt && !s.photon.visiblePathFound)
      ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "no visible light path found yet");
    // Progress towards whichever budget is set (the larger fraction when both are).
    double fraction = -1.0;
    if (s.settings.budgetIterations > 0)
      fraction = double(s.iterations) / double(s.settings.budgetIterations);
    if (s.settings.budgetSeconds > 0)
      fraction = std::max(fraction, s.elapsedSeconds / s.settings.budgetSeconds);
    if (fraction >= 0.0) {
      fraction = std::min(fraction, 1.0);
      const double eta = fraction > 0.0 ? s.elapsedSeconds * (1.0 - fraction) / fraction : 0.0;
      const std::string overlay = s.budgetReached ? "budget reached" : "ETA " + formatDuration(eta);
      ImGui::ProgressBar(float(fraction), ImVec2(-1, 0), overlay.c_str());
    }
  }
  int budgetIterations = int(ui.settings.budgetIterations);
  if (ImGui::InputInt("budget iterations", &budgetIterations, 10, 100)) {
    ui.settings.budgetIterations = uint64_t(std::max(budgetIterations, 0));
    const uint64_t b = ui.settings.budgetIterations;
    postSetting(session, EditTier::Display, "",
                [b](SessionSettings& s) { s.budgetIterations = b; });
  }
  double budgetSeconds = ui.settings.budgetSeconds;
  if (ImGui::InputDouble("budget seconds", &budgetSeconds, 10.0, 60.0, "%.0f")) {
    ui.settings.budgetSeconds = std::max(budgetSeconds, 0.0);
    const double b = ui.settings.budgetSeconds;
    postSetting(session, EditTier::Display, "", [b](SessionSettings& s) { s.budgetSeconds = b; });
  }
  ImGui::TextDisabled("0 = no budget");
  ImGui::Text("GUI frame %.1f ms, every %.1f ms (%.0f fps)", ui.guiFrameMilliseconds,
              ui.frameIntervalMilliseconds, ImGui::GetIO().Framerate);
  ImGui::End();
}

}  // namespace quartet::ui

// Display: exposure, tone curve, shown image (estimate or one chain), view mode, false-colour
// range, zoom, hover readout.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "integrator/render_methods.h"
#include "panels.h"

namespace quartet::ui {

namespace {

// The estimate or one chain's contribution; only the chains the running method enables.
void drawChainViewControl(UiState& ui) {
  DisplaySettings& d = ui.display;
  const SessionSettings& running = ui.frame ? ui.frame->stats.settings : ui.settings;
  const RenderMethod* runningMethod = findRenderMethod(running.method);
  const PhotonMethod* method = runningMethod ? runningMethod->photon : nullptr;
  const char* labels[kChainCount + 1] = {"estimate"};
  int views[kChainCount + 1] = {kEstimateView};
  int count = 1, current = 0;
  for (int c = 0; method && c < kChainCount; ++c) {
    if (!method->chains[c]) continue;
    if (d.chainView == c) current = count;
    labels[count] = kChainNames[c];
    views[count++] = c;
  }
  ImGui::BeginDisabled(!method);
  if (ImGui::Combo("image", &current, labels, count)) d.chainView = views[current];
  ImGui::EndDisabled();
  tierLabel(EditTier::Display);
  if (!method) {
    ImGui::TextDisabled("per-chain view needs a photon method");
  } else if (d.chainView != kEstimateView && current == 0) {
    ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "%s does not run that chain: showing the estimate",
                       std::string(method->name).c_str());
  } else if (d.chainView != kEstimateView) {
    ImGui::TextDisabled(
        "chain %d's share of the photon term (no direct light), from the "
        "iterations since a chain view was chosen",
        d.chainView);
  }
}

}  // namespace

void drawDisplayPanel(RenderSession& /*session*/, UiState& ui) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8, 286), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(340.f, screen.x * 0.3f), 270), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Display", &ui.panels.display)) return ImGui::End();
  DisplaySettings& d = ui.display;
  ImGui::SliderFloat("exposure", &d.exposureStops, -10.f, 10.f, "%+.1f stops");
  tierLabel(EditTier::Display);
  int curve = d.curve == ToneCurve::AcesFilmic ? 1 : 0;
  static const char* kCurves[] = {"clamp", "ACES filmic"};
  if (ImGui::Combo("tone curve", &curve, kCurves, 2))
    d.curve = curve ? ToneCurve::AcesFilmic : ToneCurve::Clamp;
  tierLabel(EditTier::Display);
  int mode = static_cast<int>(d.mode);
  static const char* kModes[] = {"colour", "false colour (log2 luminance)",
                                 "difference vs reference", "relative error vs reference"};
  if (ImGui::Combo("view", &mode, kModes, 4)) d.mode = static_cast<DisplayMode>(mode);
  tierLabel(EditTier::Display);
  drawChainViewControl(ui);
  if (d.mode == DisplayMode::FalseColor) {
    ImGui::DragFloatRange2("log2 Y range", &d.falseColorMinStops, &d.falseColorMaxStops, 0.1f,
                           -30.f, 30.f);
    d.falseColorMaxStops = std::max(d.falseColorMaxStops, d.falseColorMinStops + 0.1f);
    ImGui::TextDisabled("black < blue < green < yellow < red");
  }
  if ((d.mode == DisplayMode::Difference || d.mode == DisplayMode::RelativeError) &&
      !(ui.frame && ui.frame->reference))
    ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "load a reference (Convergence) of the same size");
  ImGui::SliderFloat("zoom", &ui.zoom, 0.125f, 32.f, "%.3gx", ImGuiSliderFlags_Logarithmic);
  ImGui::SameLine();
  if (ImGui::SmallButton("fit")) ui.zoom = 1.f, ui.panX = ui.panY = 0.f;
  ImGui::Separator();
  const SessionFrame* f = ui.frame.get();
  if (f && ui.hover.valid && ui.hover.x < f->image.width && ui.hover.y < f->image.height) {
    const size_t i = size_t(ui.hover.y) * f->image.width + ui.hover.x;
    const vec3 c = f->shownImage(d.chainView).at(ui.hover.x, ui.hover.y);
    ImGui::Text("pixel (%d, %d)", ui.hover.x, ui.hover.y);
    ImGui::Text("linear RGB %.4g %.4g %.4g", c.r, c.g, c.b);
    if (i < f->sampleCount.size())
      ImGui::Text("%s %.4g", f->stats.settings.pathTracer() ? "samples" : "photon count N",
                  f->sampleCount[i]);
    if (i < f->radius.size()) ImGui::Text("radius %.4g", f->radius[i]);
    if (f->reference) {
      const vec3 r = f->reference->at(ui.hover.x, ui.hover.y);
      ImGui::Text("reference %.4g %.4g %.4g", r.r, r.g, r.b);
    }
  } else {
    ImGui::TextDisabled("hover the image to read a pixel");
  }
  ImGui::TextDisabled("drag: orbit  shift+drag: pan  right drag: dolly");
  ImGui::TextDisabled("wheel: zoom  middle drag: move the image");
  ImGui::End();
}

}  // namespace quartet::ui

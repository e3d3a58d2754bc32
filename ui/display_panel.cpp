// Display: exposure, tone curve, view mode, false-colour range, zoom, hover readout.
#include <imgui.h>

#include <algorithm>

#include "panels.h"

namespace quartet::ui {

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
    const vec3 c = f->image.at(ui.hover.x, ui.hover.y);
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

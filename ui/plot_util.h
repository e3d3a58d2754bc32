#pragma once
// PlotLines over a history series with its current range in the overlay.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace quartet::ui {

inline void plotSeries(const char* id, const std::vector<float>& values, float height,
                       const char* format = "%.3g") {
  if (values.empty()) {
    ImGui::TextDisabled("(no data yet)");
    return;
  }
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  char overlay[96];
  char pattern[48];
  std::snprintf(pattern, sizeof pattern, "now %s  [%s, %s]", format, format, format);
  std::snprintf(overlay, sizeof overlay, pattern, values.back(), *lo, *hi);
  const float pad = (*hi - *lo) * 0.05f + 1e-12f;
  ImGui::PlotLines(id, values.data(), int(values.size()), 0, overlay, *lo - pad, *hi + pad,
                   ImVec2(std::max(ImGui::GetContentRegionAvail().x, 40.f), height));
}

}  // namespace quartet::ui

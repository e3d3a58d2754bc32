// Settings: every setting of session/setting_table.h that has a row, applied live by tier, the tier
// shown beside each control; then the scene file and the environment light.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <type_traits>
#include <variant>

#include "panels.h"
#include "session/setting_table.h"
#include "settings_rows.h"

namespace quartet::ui {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The environment (scene/environment.h): a map file or a constant colour, strength and rotation.
// Each change re-lights the loaded scene (scene tier, without reading the glTF again).
void drawEnvironmentControls(RenderSession& session, UiState& ui) {
  EnvironmentSettings& e = ui.settings.environment;
  auto post = [&](const std::string& what) {
    const EnvironmentSettings value = e;
    postSetting(session, EditTier::Scene, what,
                [value](SessionSettings& t) { t.environment = value; });
  };
  ImGui::InputText("map (.exr, .hdr)", &ui.environmentPathInput);
  tierLabel(EditTier::Scene);
  if (ImGui::Button("Load map") && !ui.environmentPathInput.empty()) {
    e.file = ui.environmentPathInput;
    post("environment map " + ui.environmentPathInput);
  }
  ImGui::SameLine();
  if (ImGui::Button("None")) {
    e = EnvironmentSettings{};
    post("no environment");
  }
  ImGui::SameLine();
  ImGui::TextDisabled("or drop an .exr/.hdr on the window");
  bool constant = e.file.empty() && e.color.has_value();
  vec3 color = e.color.value_or(vec3(1.f));
  if (ImGui::Checkbox("constant colour", &constant)) {
    if (constant) {
      e.file.clear();
      e.color = color;
    } else {
      e.color.reset();
    }
    post(constant ? "constant environment" : "no constant environment");
  }
  if (constant) {
    ImGui::SameLine();
    if (ImGui::ColorEdit3("##sky", &color.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR))
      e.color = color;
    if (ImGui::IsItemDeactivatedAfterEdit()) post("environment colour");
  }
  if (!e.enabled()) return ImGui::TextDisabled("(no environment: the scene's own lights only)");
  ImGui::DragFloat("strength", &e.strength, 0.01f, 1e-4f, 1e6f, "%.4g",
                   ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit()) post("environment strength = " + number(e.strength));
  tierLabel(EditTier::Scene);
  ImGui::DragFloat("rotation (deg)", &e.rotationDegrees, 0.5f, -360.f, 360.f, "%.1f");
  if (ImGui::IsItemDeactivatedAfterEdit())
    post("environment rotation = " + number(e.rotationDegrees));
  tierLabel(EditTier::Scene);
}

// One row of session/setting_table.h: a control by the setting's type, its tier beside it and its
// help as the tooltip. Drags and text fields post when released, so one drag is one edit; the
// edit carries this setting alone, applied on top of whatever else is queued.
void drawSettingRow(RenderSession& session, const SettingRow& row, SessionSettings& s) {
  const SettingSpec& spec = *row.spec;
  const std::string& label = row.label;
  bool post = false;
  if (!spec.field) {
    const std::string current = spec.word.get(s);
    if (ImGui::BeginCombo(label.c_str(), current.c_str())) {
      for (std::string_view w : spec.words) {
        const std::string word(w);
        if (ImGui::Selectable(word.c_str(), word == current) && word != current) {
          spec.word.set(s, word);
          post = true;
        }
      }
      ImGui::EndCombo();
    }
  } else {
    // Drag bounds: an open end nudged inside, no upper clamp for an unbounded setting.
    const bool bounded = spec.max < 1e29;
    const double span = bounded ? spec.max - spec.min : 0.0;
    const double lo =
        spec.minOpen ? spec.min + (spec.logarithmic || !bounded ? 1e-8 : 1e-3 * span) : spec.min;
    const double hi = !bounded ? 1e9 : spec.maxOpen ? spec.max - 1e-3 * span : spec.max;
    const ImGuiSliderFlags flags = spec.logarithmic ? ImGuiSliderFlags_Logarithmic : 0;
    // At 0 a setting with a meaning for it shows that meaning ("auto") instead of the number.
    auto format = [&](const char* number) {
      return row.zeroText.empty() ? number : row.zeroText.c_str();
    };
    std::visit(
        [&](auto* v) {
          using T = std::remove_pointer_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>) {
            post = ImGui::Checkbox(label.c_str(), v);
          } else if constexpr (std::is_same_v<T, std::string>) {
            ImGui::InputText(label.c_str(), v);
            post = ImGui::IsItemDeactivatedAfterEdit();
          } else if constexpr (std::is_same_v<T, int>) {
            ImGui::DragInt(label.c_str(), v, spec.dragSpeed, int(lo), int(std::min(hi, 2e9)),
                           format("%d"), flags);
            post = ImGui::IsItemDeactivatedAfterEdit();
          } else if constexpr (std::is_same_v<T, uint64_t>) {
            const uint64_t min = uint64_t(lo), max = uint64_t(std::min(hi, 1.8e19));
            ImGui::DragScalar(label.c_str(), ImGuiDataType_U64, v, spec.dragSpeed, &min, &max,
                              nullptr, flags);
            post = ImGui::IsItemDeactivatedAfterEdit();
          } else if constexpr (std::is_same_v<T, float>) {
            ImGui::DragFloat(label.c_str(), v, spec.dragSpeed, float(lo), float(hi), format("%.4g"),
                             flags);
            post = ImGui::IsItemDeactivatedAfterEdit();
          } else if constexpr (std::is_same_v<T, double>) {
            ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, v, spec.dragSpeed, &lo, &hi,
                              format("%.4g"), flags);
            post = ImGui::IsItemDeactivatedAfterEdit();
          } else {
            // Lists are an executable's own options (quartet-bench's); no session setting is one.
            ImGui::TextDisabled("%s: %s", label.c_str(), row.value.c_str());
          }
        },
        spec.field(s));
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%.*s", int(spec.help.size()), spec.help.data());
  tierLabel(spec.tier);
  if (post) {
    const SessionSettings value = s;
    const SettingSpec* p = &spec;
    postSetting(session, spec.tier, label + " = " + settingText(spec, value),
                [p, value](SessionSettings& t) { copySetting(*p, value, t); });
  }
}

}  // namespace

void drawSettingsPanel(RenderSession& session, UiState& ui) {
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(screen.x - 548, 672), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(540, std::max(200.f, screen.y - 680)), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Settings", &ui.panels.settings)) return ImGui::End();
  SessionSettings& s = ui.settings;
  // Every row of the settings table (settings_rows.h), under its tier's header; the scene header
  // ends with the scene file.
  for (const SettingsHeader& header : settingsHeaders()) {
    const std::string title(header.title);
    if (!ImGui::CollapsingHeader(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) continue;
    for (const SettingRow& row : settingRows(s, header.tier)) drawSettingRow(session, row, s);
    if (header.tier != EditTier::Scene) continue;
    ImGui::InputText("scene", &ui.scenePathInput);
    tierLabel(EditTier::Scene);
    if (ImGui::Button("Open")) {
      const std::string path = ui.scenePathInput;
      s.scenePath = path;
      postSetting(session, EditTier::Scene, "open " + path,
                  [path](SessionSettings& t) { t.scenePath = path; });
    }
    ImGui::SameLine();
    if (ImGui::Button("Reload")) {
      SessionEdit reload = makeEdit(EditTier::Scene, "reload", nullptr);
      reload.reloadScene = true;
      session.post(std::move(reload));
    }
    ImGui::SameLine();
    ImGui::TextDisabled("or drop a .gltf on the window");
  }
  if (ImGui::CollapsingHeader("Environment light", ImGuiTreeNodeFlags_DefaultOpen))
    drawEnvironmentControls(session, ui);
  ImGui::End();
}

}  // namespace quartet::ui

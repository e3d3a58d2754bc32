// The Settings panel shows every setting of session/setting_table.h that has a row: the row
// model lists each once, under its tier's header, with its label and "auto" text; the panel,
// drawn by Dear ImGui without a backend, renders each row's label.
#include "settings_rows.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <map>
#include <string>

#include "panels.h"

namespace quartet::ui {
namespace {

SessionSettings panelSettings() {
  SessionSettings s;
  s.scenePath = "scene.gltf";  // nothing is loaded: the session never runs here
  s.photon.width = s.photon.height = 32;
  return s;
}

TEST(SettingsRows, EveryTableSettingWithARowIsListedOnceUnderItsTier) {
  const SessionSettings s = panelSettings();
  std::map<const SettingSpec*, int> listed;
  for (const SettingsHeader& header : settingsHeaders())
    for (const SettingRow& row : settingRows(s, header.tier)) {
      ++listed[row.spec];
      EXPECT_EQ(row.tier, header.tier) << row.label;
      EXPECT_EQ(row.spec->tier, header.tier) << row.label;
      EXPECT_EQ(row.label, row.spec->label);
    }
  for (const SettingSpec& spec : settingTable())
    EXPECT_EQ(listed[&spec], spec.settingsRow ? 1 : 0) << spec.key;
}

TEST(SettingsRows, ZeroShowsWhatItMeans) {
  SessionSettings s = panelSettings();
  auto rowOf = [&](std::string_view key) {
    const SettingSpec* spec = findSetting(key);
    for (const SettingRow& row : settingRows(s, spec->tier))
      if (row.spec == spec) return row;
    ADD_FAILURE() << key << " has no row";
    return SettingRow{};
  };
  s.photon.radiusScale = 0.f;
  EXPECT_EQ(rowOf("radiusScale").value, "auto");
  EXPECT_EQ(rowOf("radiusScale").zeroText, "auto");
  s.photon.radiusScale = 2.f;
  EXPECT_EQ(rowOf("radiusScale").value, "2");
  EXPECT_EQ(rowOf("radiusScale").zeroText, "");
  s.photon.threads = 0;
  EXPECT_EQ(rowOf("threads").value, "all cores");
  s.photon.alpha = 0.7;
  EXPECT_EQ(rowOf("alpha").value, "0.7");
  EXPECT_EQ(rowOf("direct").value, "nee");
}

// The panel itself, one frame of Dear ImGui with the text it renders logged (ImGui's log, to a
// clipboard of our own): every row's label is drawn, and the "auto" of a setting at 0.
TEST(SettingsRows, ThePanelDrawsEveryRow) {
  SessionLog log(false);
  RenderSession session(panelSettings(), {}, &log);
  UiState ui = makeUiState(session.settings(), {});
  ui.panels.settings = true;

  IMGUI_CHECKVERSION();
  ImGuiContext* context = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(1280.f, 4000.f);  // tall: the panel opens tall enough for every row
  io.DeltaTime = 1.f / 60.f;
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  // The log ends with the panel's window (ImGui::End), handing what it captured to the clipboard.
  std::string text;
  io.ClipboardUserData = &text;
  io.SetClipboardTextFn = [](void* user, const char* clip) {
    *static_cast<std::string*>(user) = clip;
  };
  for (int frame = 0; frame < 2; ++frame) {  // the second frame has the window laid out
    text.clear();
    ImGui::NewFrame();
    ImGui::LogToClipboard();
    drawSettingsPanel(session, ui);
    ImGui::EndFrame();
  }
  ImGui::DestroyContext(context);

  int rows = 0;
  for (const SettingsHeader& header : settingsHeaders()) {
    EXPECT_NE(text.find(std::string(header.title)), std::string::npos) << header.title;
    for (const SettingRow& row : settingRows(ui.settings, header.tier)) {
      ++rows;
      EXPECT_NE(text.find(row.label), std::string::npos) << row.label << " not drawn in:\n" << text;
    }
  }
  EXPECT_GT(rows, 10);
  ASSERT_EQ(ui.settings.photon.radiusScale, 0.f);
  EXPECT_NE(text.find("auto"), std::string::npos) << text;
}

}  // namespace
}  // namespace quartet::ui

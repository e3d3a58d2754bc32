#pragma once
// What the Settings panel shows, without drawing it: its headers, one per edit tier that has
// rows, and under each the rows of session/setting_table.h that belong there, with the label,
// tier and value text each row shows. settings_panel.cpp draws exactly these rows, so a test can
// check the panel's content without a GL context.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "session/setting_table.h"

namespace quartet::ui {

struct SettingsHeader {
  EditTier tier;
  std::string_view title;
};

// The panel's headers in the order it draws them (the display tier has its own panel).
std::span<const SettingsHeader> settingsHeaders();

struct SettingRow {
  const SettingSpec* spec = nullptr;
  std::string label;
  EditTier tier = EditTier::Estimator;
  // What the control shows: the value, or what 0 means ("auto") when the value is 0 and the
  // setting gives 0 a meaning.
  std::string value;
  // The control's format in place of the number: zeroMeans at 0, else empty.
  std::string zeroText;
};

// The rows under the header of `tier`, in table order.
std::vector<SettingRow> settingRows(const SessionSettings& s, EditTier tier);

}  // namespace quartet::ui

#pragma once
// Every setting of a render, declared once: its JSON key, command-line flag, the viewer's row
// label, help, edit tier, accepted range and where it lives in SessionSettings. The command-line
// options of quartet and quartet-render (app/setting_options.h), validateSessionSettings' range
// checks, the viewer's Settings rows (ui/settings_panel.cpp) and the "settings" object of every
// JSON sidecar (settingsJson) are generated from this table, so a setting added here appears in
// all of them and none can drift from another. Defaults are SessionSettings' member
// initialisers; an executable may start from other values (quartet-render renders 512² by
// default), which its --help then shows.
//
// The environment light has its own declaration (scene/environment.h, app/environment_options.h)
// and is written by environmentJson: it is a scene input with a file, not a number.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "session/session_settings.h"

namespace quartet {

// Where a numeric, boolean or string setting lives.
using SettingField = std::variant<int*, uint64_t*, float*, double*, bool*, std::string*>;

// A setting whose values are words (an enum, or a name from a list).
struct WordAccess {
  std::string (*get)(const SessionSettings&) = nullptr;
  // Stores the word's meaning; false (nothing changed) when it is not one of the words.
  bool (*set)(SessionSettings&, std::string_view) = nullptr;
};

// Which methods read a setting: the path tracer's sidecars leave photon-only ones out.
enum class SettingScope : uint8_t { Every, Photon };

struct SettingSpec {
  std::string_view key{};      // JSON key
  std::string_view flag{};     // command-line option ("--photons")
  std::string_view offFlag{};  // a boolean's option that clears it ("--eager-splat"), or ""
  std::string_view label{};    // the viewer's Settings row
  std::string_view help{};     // --help and the row's tooltip
  EditTier tier = EditTier::Estimator;
  SettingScope scope = SettingScope::Every;
  // Numbers: the accepted range (an open end excludes its bound). Strings and words: unused.
  double min = 0.0, max = 0.0;
  bool minOpen = false, maxOpen = false;
  SettingField (*field)(SessionSettings&) = nullptr;  // null for a word setting
  WordAccess word{};
  std::span<const std::string_view> words{};  // a word setting's values
  // The viewer's drag speed per pixel and logarithmic scale, for numbers.
  float dragSpeed = 1.f;
  bool logarithmic = false;
  // What 0 means, shown by the viewer's control in place of the number ("auto"), or "".
  std::string_view zeroMeans{};
  // Shown as a row of the Settings panel (the method and budgets have their own panel).
  bool settingsRow = true;
};

std::span<const SettingSpec> settingTable();
const SettingSpec* findSetting(std::string_view key);

// The setting's value as JSON (numbers as numbers, words as words).
nlohmann::json settingValue(const SettingSpec& spec, const SessionSettings& s);
// The value as text, for the session log and the viewer ("alpha = 0.7").
std::string settingText(const SettingSpec& spec, const SessionSettings& s);
// "" when the value lies in the spec's range, else one line naming the setting by its label and
// flag and giving the range.
std::string checkSettingRange(const SettingSpec& spec, const SessionSettings& s);
// Copies one setting's value from `from` into `to`.
void copySetting(const SettingSpec& spec, const SessionSettings& from, SessionSettings& to);

// The "settings" object of a sidecar: every setting of the method's scope, by key.
nlohmann::json settingsJson(const SessionSettings& s);

}  // namespace quartet

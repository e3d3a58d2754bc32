#pragma once
// Every setting of a render, declared once: its JSON key, command-line flag, the viewer's row
// label, help, edit tier, accepted range and where it lives in SessionSettings. The command-line
// options of quartet, quartet-render and quartet-bench (app/setting_options.h),
// validateSessionSettings' range checks, the viewer's Settings rows (ui/settings_panel.cpp) and the
// "settings" object of every JSON sidecar (settingsJson) are generated from this table, so a
// setting added here appears in all of them and none can drift from another. Defaults are
// SessionSettings' member initialisers; an executable may start from other values (quartet-render
// renders 512² by default), which its --help then shows.
//
// The environment light has its own declaration (scene/environment.h, app/environment_options.h)
// and is written by environmentJson: it is a scene input with a file, not a number.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "session/session_settings.h"

namespace quartet {

// Where a setting lives: a number, a flag, a string, or a comma-separated list (an executable's
// own options: the bench's scenes and methods, its memory-run sizes).
using SettingField = std::variant<int*, uint64_t*, float*, double*, bool*, std::string*,
                                  std::vector<int>*, std::vector<std::string>*>;

// A setting whose values are words (an enum, or a name from a list), in settings of type S.
template <class S>
struct WordAccessOf {
  std::string (*get)(const S&) = nullptr;
  // Stores the word's meaning; false (nothing changed) when it is not one of the words.
  bool (*set)(S&, std::string_view) = nullptr;
};
using WordAccess = WordAccessOf<SessionSettings>;

// Which renders read a setting: the path tracer's sidecars leave photon-only ones out, and
// quartet-render offers no viewer-only one (snapshots and autosave).
enum class SettingScope : uint8_t { Every, Photon, Viewer };

// One setting of settings type S. The session's table (S = SessionSettings) below; an executable
// with options of its own (quartet-render's budget, quartet-bench's schedule) declares them in a
// table of the same kind over its own options struct, so that its command line
// (app/setting_options.h), range checks (checkSettingRanges) and JSON (settingsJsonOf) come from
// one declaration too.
template <class S>
struct SettingSpecOf {
  std::string_view key{};      // JSON key
  std::string_view flag{};     // command-line option ("--photons")
  std::string_view offFlag{};  // a boolean's option that clears it ("--eager-splat"), or ""
  std::string_view label{};    // the viewer's Settings row; names the setting in messages
  std::string_view help{};     // --help and the row's tooltip
  EditTier tier = EditTier::Estimator;
  SettingScope scope = SettingScope::Every;
  // Numbers, and each entry of a list of numbers: the accepted range (an open end excludes its
  // bound). Strings and words: unused.
  double min = 0.0, max = 0.0;
  bool minOpen = false, maxOpen = false;
  SettingField (*field)(S&) = nullptr;  // null for a word setting
  WordAccessOf<S> word{};
  // A word setting's values, or the words each entry of a list of strings must be (none: any).
  std::span<const std::string_view> words{};
  // The viewer's drag speed per pixel and logarithmic scale, for numbers.
  float dragSpeed = 1.f;
  bool logarithmic = false;
  // What 0 means, shown by the viewer's control in place of the number ("auto"), or "".
  std::string_view zeroMeans{};
  // Shown as a row of the Settings panel (the method and budgets have their own panel).
  bool settingsRow = true;
};
using SettingSpec = SettingSpecOf<SessionSettings>;

// An upper bound that finite values pass and infinity does not: a range open above.
inline constexpr double kSettingUnbounded = 1e30;

std::span<const SettingSpec> settingTable();
const SettingSpec* findSetting(std::string_view key);

// "%g" of v, as the messages and the log write numbers.
std::string settingNumberText(double v);
// "a, b, c": the words a message offers.
std::string settingWordList(std::span<const std::string_view> words);
// The text of a setting's JSON value (on/off for booleans, a comma-separated list for lists).
std::string settingJsonText(const nlohmann::json& value);
// "" when v lies in [min, max] (open ends excluded), else "NAME must be in [min, max], not v".
std::string checkSettingNumber(const std::string& name, double v, double min, double max,
                               bool minOpen, bool maxOpen);

// The setting's value as JSON (numbers as numbers, words as words, lists as arrays).
template <class S>
nlohmann::json settingValue(const SettingSpecOf<S>& spec, const S& s) {
  if (!spec.field) return spec.word.get(s);
  // Read-only use of the accessor, which hands out pointers into a mutable S.
  const SettingField f = spec.field(const_cast<S&>(s));
  return std::visit([](auto* p) { return nlohmann::json(*p); }, f);
}

// The value as text, for the session log and the viewer ("alpha = 0.7").
template <class S>
std::string settingText(const SettingSpecOf<S>& spec, const S& s) {
  return settingJsonText(settingValue(spec, s));
}

// "" when the value lies in the spec's range (every entry, for a list), else one line naming the
// setting by its label and flag and giving the range.
template <class S>
std::string checkSettingRange(const SettingSpecOf<S>& spec, const S& s) {
  const std::string name = std::string(spec.label) + " (" + std::string(spec.flag) + ")";
  auto unknown = [&](const std::string& w) -> std::string {
    for (std::string_view allowed : spec.words)
      if (allowed == w) return {};
    return "unknown " + name + " '" + w + "' (" + settingWordList(spec.words) + ")";
  };
  if (!spec.field) return unknown(spec.word.get(s));
  auto number = [&](double v) {
    return checkSettingNumber(name, v, spec.min, spec.max, spec.minOpen, spec.maxOpen);
  };
  return std::visit(
      [&](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, bool>) {
          return {};
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          if (!spec.words.empty())
            for (const std::string& w : *p)
              if (std::string problem = unknown(w); !problem.empty()) return problem;
          return {};
        } else if constexpr (std::is_same_v<T, std::vector<int>>) {
          for (int v : *p)
            if (std::string problem = number(v); !problem.empty()) return problem;
          return {};
        } else {
          return number(static_cast<double>(*p));
        }
      },
      spec.field(const_cast<S&>(s)));
}

// The first setting of the table out of its range, "" when none is.
template <class S>
std::string checkSettingRanges(std::span<const SettingSpecOf<S>> table, const S& s) {
  for (const SettingSpecOf<S>& spec : table)
    if (std::string problem = checkSettingRange(spec, s); !problem.empty()) return problem;
  return {};
}

// Copies one setting's value from `from` into `to`.
template <class S>
void copySetting(const SettingSpecOf<S>& spec, const S& from, S& to) {
  if (!spec.field) {
    spec.word.set(to, spec.word.get(from));
    return;
  }
  const SettingField src = spec.field(const_cast<S&>(from));
  const SettingField dst = spec.field(to);
  std::visit(
      [&](auto* p) {
        using P = decltype(p);
        *std::get<P>(dst) = *p;
      },
      src);
}

// Every setting of the table by key: an executable's own options in its sidecar.
template <class S>
nlohmann::json settingsJsonOf(std::span<const SettingSpecOf<S>> table, const S& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const SettingSpecOf<S>& spec : table) j[spec.key] = settingValue(spec, s);
  return j;
}

// The "settings" object of a sidecar: every setting of the method's scope, by key, and the
// environment light; the viewer-only ones are viewerSettingsJson's.
nlohmann::json settingsJson(const SessionSettings& s);
// The viewer-only settings (snapshots and autosave), by key, for a snapshot's "viewer" object.
nlohmann::json viewerSettingsJson(const SessionSettings& s);

}  // namespace quartet

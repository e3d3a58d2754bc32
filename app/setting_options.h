#pragma once
// The command-line options of a settings table (session/setting_table.h): the session's, for the
// executables that render (quartet, quartet-render, quartet-bench), and an executable's own
// (quartet-render's budget, quartet-bench's schedule). Flags, help and defaults come from the
// table, and values are checked against its ranges after parsing (validateSessionSettings,
// checkSettingRanges), so a CLI and the viewer cannot disagree on what a setting means or accepts.
#include <CLI/CLI.hpp>

#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "session/setting_table.h"

namespace quartet {

// Adds an option per setting of `table` the filter keeps, bound to its field in s. Defaults shown
// by --help are s's values when this is called. A word is checked while parsing; a list of words
// too, each entry; numbers are checked by the table's ranges afterwards.
template <class S, class Keep>
void addSettingOptions(CLI::App& app, std::span<const SettingSpecOf<S>> table, S& s, Keep&& keep) {
  for (const SettingSpecOf<S>& spec : table) {
    if (!keep(spec)) continue;
    const std::string flag(spec.flag), help(spec.help);
    // "" for one of the words, else what is wrong with w.
    auto unknown = [words = spec.words](const std::string& w) -> std::string {
      for (std::string_view allowed : words)
        if (allowed == w) return {};
      return "unknown value '" + w + "' (" + settingWordList(words) + ")";
    };
    if (!spec.field) {
      const SettingSpecOf<S>* p = &spec;
      app.add_option_function<std::string>(
             flag,
             [p, &s, unknown](const std::string& w) {
               if (!p->word.set(s, w)) throw CLI::ValidationError(std::string(p->flag), unknown(w));
             },
             help)
          ->default_str(spec.word.get(s));
    } else {
      std::visit(
          [&](auto* field) {
            using T = std::remove_pointer_t<decltype(field)>;
            if constexpr (std::is_same_v<T, bool>) {
              const std::string both =
                  spec.offFlag.empty() ? flag : flag + ",!" + std::string(spec.offFlag);
              app.add_flag(both, *field, help);
            } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
              CLI::Option* list =
                  app.add_option(flag, *field, help)->delimiter(',')->capture_default_str();
              if (!spec.words.empty()) list->check(unknown, "");
            } else if constexpr (std::is_same_v<T, std::vector<int>>) {
              app.add_option(flag, *field, help)->delimiter(',')->capture_default_str();
            } else {
              app.add_option(flag, *field, help)->capture_default_str();
            }
          },
          spec.field(s));
    }
  }
}

template <class S>
void addSettingOptions(CLI::App& app, std::span<const SettingSpecOf<S>> table, S& s) {
  addSettingOptions(app, table, s, [](const SettingSpecOf<S>&) { return true; });
}

// The session's settings that the filter keeps.
template <class Keep>
void addSettingOptions(CLI::App& app, SessionSettings& s, Keep&& keep) {
  addSettingOptions(app, settingTable(), s, std::forward<Keep>(keep));
}

inline void addSettingOptions(CLI::App& app, SessionSettings& s) {
  addSettingOptions(app, settingTable(), s);
}

}  // namespace quartet

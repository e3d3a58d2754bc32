#pragma once
// The command-line options of every setting in session/setting_table.h, for the executables that
// render (quartet, quartet-render): flags, help and defaults come from the table, and values are
// checked by validateSessionSettings after parsing, so a CLI and the viewer cannot disagree on
// what a setting means or accepts.
#include <CLI/CLI.hpp>

#include <string>
#include <type_traits>

#include "session/setting_table.h"

namespace quartet {

// Adds an option per setting the filter keeps, bound to its field in s. Defaults shown by --help
// are s's values when this is called.
template <class Keep>
void addSettingOptions(CLI::App& app, SessionSettings& s, Keep&& keep) {
  for (const SettingSpec& spec : settingTable()) {
    if (!keep(spec)) continue;
    const std::string flag(spec.flag), help(spec.help);
    if (!spec.field) {
      const SettingSpec* p = &spec;
      app.add_option_function<std::string>(
             flag,
             [p, &s](const std::string& w) {
               if (!p->word.set(s, w)) {
                 std::string list;
                 for (std::string_view allowed : p->words)
                   list += (list.empty() ? "" : ", ") + std::string(allowed);
                 throw CLI::ValidationError(std::string(p->flag),
                                            "unknown value '" + w + "' (" + list + ")");
               }
             },
             help)
          ->default_str(spec.word.get(s));
      continue;
    }
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, bool>) {
            const std::string both =
                spec.offFlag.empty() ? flag : flag + ",!" + std::string(spec.offFlag);
            app.add_flag(both, *field, help);
          } else {
            app.add_option(flag, *field, help)->capture_default_str();
          }
        },
        spec.field(s));
  }
}

inline void addSettingOptions(CLI::App& app, SessionSettings& s) {
  addSettingOptions(app, s, [](const SettingSpec&) { return true; });
}

}  // namespace quartet

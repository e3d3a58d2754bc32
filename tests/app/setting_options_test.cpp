#include "setting_options.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace quartet {
namespace {

// A command-line value for a setting, inside its range and different from its default.
std::vector<std::string> argumentsFor(const SettingSpec& spec, const SessionSettings& s) {
  const std::string flag(spec.flag);
  if (!spec.field) return {flag, std::string(spec.words.back())};
  SessionSettings copy = s;
  return std::visit(
      [&](auto* p) -> std::vector<std::string> {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          return {*p && !spec.offFlag.empty() ? std::string(spec.offFlag) : flag};
        } else if constexpr (std::is_same_v<T, std::string>) {
          return {flag, "changed"};
        } else {
          // Halfway between the lower end and the default, or just above the lower end.
          const double lo = spec.min, v = static_cast<double>(*p);
          double x = spec.minOpen || v > lo ? 0.5 * (lo + v) : lo + 1.0;
          if (std::is_integral_v<T>) x = x == v ? v + 1.0 : std::floor(x) + (x == lo ? 1 : 0);
          if (x == v) x = v + 1.0;
          char text[32];
          std::snprintf(text, sizeof text, std::is_integral_v<T> ? "%.0f" : "%.9g", x);
          return {flag, text};
        }
      },
      spec.field(copy));
}

// Every setting of the table is an option of addSettingOptions; parsing its flag changes that
// setting, and that setting alone, in the settings the options are bound to.
TEST(SettingOptions, EverySettingParsesIntoItsField) {
  for (const SettingSpec& spec : settingTable()) {
    SessionSettings s;
    CLI::App app;
    addSettingOptions(app, s);
    const SessionSettings before = s;
    std::vector<std::string> args = argumentsFor(spec, before);
    std::vector<const char*> argv{"test"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    ASSERT_NO_THROW(app.parse(static_cast<int>(argv.size()), argv.data())) << spec.key;
    EXPECT_NE(settingValue(spec, s), settingValue(spec, before)) << spec.key << " " << args[0];
    for (const SettingSpec& other : settingTable()) {
      if (&other == &spec) continue;
      EXPECT_EQ(settingValue(other, s), settingValue(other, before))
          << args[0] << " changed " << other.key;
    }
  }
}

TEST(SettingOptions, AnUnknownWordIsRefusedByTheParser) {
  SessionSettings s;
  CLI::App app;
  addSettingOptions(app, s);
  const std::array<const char*, 3> argv{"test", "--mis", "bogus"};
  EXPECT_THROW(app.parse(3, argv.data()), CLI::ValidationError);
}

std::string helpOf(const std::string& executable) {
  const std::string command = std::string(QUARTET_BIN_DIR) + "/" + executable + " --help";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {};
  std::string out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  pclose(pipe);
  return out;
}

// The executables that render declare their settings through the table: each flag is in their
// --help (quartet-render's budget is its own --spp / --iterations / --time trio).
TEST(SettingOptions, TheExecutablesOfferEverySetting) {
  const std::string viewer = helpOf("quartet"), render = helpOf("quartet-render");
  ASSERT_NE(viewer.find("Usage"), std::string::npos) << viewer;
  ASSERT_NE(render.find("Usage"), std::string::npos) << render;
  // "  --flag " or "  --flag,": not a longer flag that starts with it (--photons-per-point).
  auto offers = [](const std::string& help, std::string_view flag) {
    const std::string f = "  " + std::string(flag);
    return help.find(f + " ") != std::string::npos || help.find(f + ",") != std::string::npos;
  };
  for (const SettingSpec& spec : settingTable()) {
    EXPECT_TRUE(offers(viewer, spec.flag)) << "quartet " << spec.flag;
    if (spec.key == "budgetIterations" || spec.key == "budgetSeconds") continue;
    EXPECT_TRUE(offers(render, spec.flag)) << "quartet-render " << spec.flag;
  }
}

}  // namespace
}  // namespace quartet

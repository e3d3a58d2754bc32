#include "setting_options.h"

#include "bench/bench_options.h"
#include "render/render_options.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace quartet {
namespace {

// A command-line value for a setting, inside its range and different from its default.
template <class S>
std::vector<std::string> argumentsFor(const SettingSpecOf<S>& spec, const S& s) {
  const std::string flag(spec.flag);
  if (!spec.field) return {flag, std::string(spec.words.back())};
  S copy = s;
  return std::visit(
      [&](auto* p) -> std::vector<std::string> {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          return {*p && !spec.offFlag.empty() ? std::string(spec.offFlag) : flag};
        } else if constexpr (std::is_same_v<T, std::string>) {
          return {flag, "changed"};
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          // Two entries, as the list is written: comma-separated.
          const std::string w = spec.words.empty() ? "changed" : std::string(spec.words.back());
          return {flag, w + "," + w};
        } else if constexpr (std::is_same_v<T, std::vector<int>>) {
          const std::string v = std::to_string(static_cast<int>(spec.min) + 1);
          return {flag, v + "," + v};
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

// Every setting of a table is an option of addSettingOptions; parsing its flag changes that
// setting, and that setting alone, in the settings the options are bound to, to a value the
// table's ranges accept.
template <class S>
void expectEverySettingParsesIntoItsField(std::span<const SettingSpecOf<S>> table, const S& start) {
  for (const SettingSpecOf<S>& spec : table) {
    S s = start;
    CLI::App app;
    addSettingOptions(app, table, s);
    const S before = s;
    std::vector<std::string> args = argumentsFor(spec, before);
    std::vector<const char*> argv{"test"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    ASSERT_NO_THROW(app.parse(static_cast<int>(argv.size()), argv.data())) << spec.key;
    EXPECT_NE(settingValue(spec, s), settingValue(spec, before)) << spec.key << " " << args[0];
    EXPECT_EQ(checkSettingRange(spec, s), "") << spec.key;
    for (const SettingSpecOf<S>& other : table) {
      if (&other == &spec) continue;
      EXPECT_EQ(settingValue(other, s), settingValue(other, before))
          << args[0] << " changed " << other.key;
    }
  }
}

TEST(SettingOptions, EverySettingParsesIntoItsField) {
  expectEverySettingParsesIntoItsField(settingTable(), SessionSettings{});
}

TEST(SettingOptions, EveryRenderOptionParsesIntoItsField) {
  expectEverySettingParsesIntoItsField(renderOptionTable(), RenderOptions{});
}

TEST(SettingOptions, EveryBenchOptionParsesIntoItsField) {
  expectEverySettingParsesIntoItsField(benchOptionTable(), BenchOptions{});
}

// A word outside a list setting's words is refused while parsing, as a single word is.
TEST(SettingOptions, AnUnknownMethodInAListIsRefusedByTheParser) {
  BenchOptions o;
  CLI::App app;
  addSettingOptions(app, benchOptionTable(), o);
  const std::array<const char*, 3> argv{"test", "--methods", "sppm,mlt"};
  EXPECT_THROW(app.parse(3, argv.data()), CLI::ValidationError);
}

// OUT/results.json records every setting the bench's runs read: the bench's own table and the
// session's table (its method and budget aside, which the bench's --methods and --time give).
TEST(SettingOptions, TheBenchRecordsEverySetting) {
  BenchOptions o;
  o.settings.photon.photonsPerIteration = 1234;
  const nlohmann::json j = benchSettingsJson(o);
  for (const SettingSpecOf<BenchOptions>& spec : benchOptionTable())
    EXPECT_EQ(j["bench"][std::string(spec.key)], settingValue(spec, o)) << spec.key;
  for (const SettingSpec& spec : settingTable()) {
    if (spec.scope == SettingScope::Viewer || spec.key == "method" ||
        spec.key == "budgetIterations" || spec.key == "budgetSeconds")
      continue;
    EXPECT_EQ(j["settings"][std::string(spec.key)], settingValue(spec, o.settings)) << spec.key;
  }
  EXPECT_EQ(j["settings"]["photonsPerIteration"], 1234);
  EXPECT_TRUE(j["settings"].contains("environment"));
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

// "  --flag " or "  --flag,": not a longer flag that starts with it (--photons-per-point).
bool offers(const std::string& help, std::string_view flag) {
  const std::string f = "  " + std::string(flag);
  return help.find(f + " ") != std::string::npos || help.find(f + ",") != std::string::npos;
}

// The executables declare their settings through the tables: each flag is in their --help. The
// viewer offers every session setting; quartet-render those it renders with (its budget is its
// own table's) and none of the viewer's; quartet-bench the settings its runs share and its own.
TEST(SettingOptions, TheExecutablesOfferEverySetting) {
  const std::string viewer = helpOf("quartet"), render = helpOf("quartet-render"),
                    bench = helpOf("quartet-bench");
  ASSERT_NE(viewer.find("Usage"), std::string::npos) << viewer;
  ASSERT_NE(render.find("Usage"), std::string::npos) << render;
  ASSERT_NE(bench.find("Usage"), std::string::npos) << bench;
  for (const SettingSpec& spec : settingTable()) {
    EXPECT_TRUE(offers(viewer, spec.flag)) << "quartet " << spec.flag;
    if (spec.scope == SettingScope::Viewer) {
      EXPECT_FALSE(offers(render, spec.flag)) << "quartet-render " << spec.flag;
    }
    if (renderOffersSetting(spec)) {
      EXPECT_TRUE(offers(render, spec.flag)) << "quartet-render " << spec.flag;
    }
    // The bench's --time is its own (seconds per run), not the session's budget.
    const bool benchOwnFlag =
        std::any_of(benchOptionTable().begin(), benchOptionTable().end(),
                    [&](const SettingSpecOf<BenchOptions>& own) { return own.flag == spec.flag; });
    if (!benchOwnFlag) {
      EXPECT_EQ(offers(bench, spec.flag), benchOffersSetting(spec))
          << "quartet-bench " << spec.flag;
    }
  }
  for (const SettingSpecOf<RenderOptions>& spec : renderOptionTable())
    EXPECT_TRUE(offers(render, spec.flag)) << "quartet-render " << spec.flag;
  for (const SettingSpecOf<BenchOptions>& spec : benchOptionTable())
    EXPECT_TRUE(offers(bench, spec.flag)) << "quartet-bench " << spec.flag;
}

}  // namespace
}  // namespace quartet

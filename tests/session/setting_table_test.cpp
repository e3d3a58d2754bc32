#include "session/setting_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "session/render_session.h"

namespace quartet {
namespace {

SessionSettings photonSettings() {
  SessionSettings s;
  s.scenePath = "scene.gltf";  // validation needs a scene; nothing is loaded here
  s.method = "fourchain";
  s.photon.width = s.photon.height = 32;
  return s;
}

// Every setting's value by key: the sidecars' "settings" object and the snapshot's viewer-only
// settings together.
nlohmann::json everySettingJson(const SessionSettings& s) {
  nlohmann::json j = settingsJson(s);
  j.update(viewerSettingsJson(s));
  return j;
}

bool numeric(const SettingSpec& spec) {
  if (!spec.field) return false;
  SessionSettings s;
  return std::visit(
      [](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        return std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
      },
      spec.field(s));
}

// Sets a numeric setting to v through its field (rounded for integers).
void setNumber(const SettingSpec& spec, SessionSettings& s, double v) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_arithmetic_v<T>) *p = static_cast<T>(v);
      },
      spec.field(s));
}

// The one rule between settings the ranges do not state: min ≤ initial ≤ max mutation size. After
// one of the three is set, the other two are moved to keep it, so a range's end is tested alone.
void keepMutationsOrdered(const SettingSpec& spec, SessionSettings& s) {
  PhotonSettings& p = s.photon;
  if (spec.key == "mutationMin") {
    p.maxMutation = std::max(p.maxMutation, p.minMutation);
    p.initialMutation = std::clamp(p.initialMutation, p.minMutation, p.maxMutation);
  } else if (spec.key == "mutationMax") {
    p.minMutation = std::min(p.minMutation, p.maxMutation);
    p.initialMutation = std::clamp(p.initialMutation, p.minMutation, p.maxMutation);
  } else if (spec.key == "mutationInitial") {
    p.minMutation = std::min(p.minMutation, p.initialMutation);
    p.maxMutation = std::max(p.maxMutation, p.initialMutation);
  }
}

TEST(SettingTable, KeysFlagsAndLabelsAreUnique) {
  std::set<std::string_view> keys, flags, labels;
  for (const SettingSpec& spec : settingTable()) {
    EXPECT_TRUE(keys.insert(spec.key).second) << spec.key;
    EXPECT_TRUE(flags.insert(spec.flag).second) << spec.flag;
    EXPECT_TRUE(labels.insert(spec.label).second) << spec.label;
    EXPECT_EQ(spec.flag.substr(0, 2), "--") << spec.key;
    EXPECT_FALSE(spec.help.empty()) << spec.key;
    EXPECT_EQ(findSetting(spec.key), &spec);
    EXPECT_EQ(spec.field == nullptr, !spec.words.empty()) << spec.key << ": a field or words";
  }
}

// The sidecars' "settings" object (quartet-render's, the viewer's snapshots') is the table:
// every setting of the method's scope under its key, with the value the settings hold; the
// viewer-only ones are in viewerSettingsJson (a snapshot's "viewer"), and only there.
TEST(SettingTable, EverySettingIsInTheJsonOfItsScope) {
  SessionSettings s = photonSettings();
  const nlohmann::json photon = settingsJson(s), viewer = viewerSettingsJson(s);
  s.method = "pt";
  const nlohmann::json pt = settingsJson(s);
  for (const SettingSpec& spec : settingTable()) {
    const bool viewerOnly = spec.scope == SettingScope::Viewer;
    EXPECT_EQ(photon.contains(spec.key), !viewerOnly) << spec.key;
    EXPECT_EQ(viewer.contains(spec.key), viewerOnly) << spec.key;
    EXPECT_EQ(pt.contains(spec.key), spec.scope == SettingScope::Every) << spec.key;
  }
  EXPECT_EQ(viewer["snapshotFolder"], s.snapshotFolder);
  EXPECT_EQ(photon["photonsPerIteration"], s.photon.photonsPerIteration);
  EXPECT_EQ(photon["exchangeInterval"], s.photon.exchangeInterval);
  EXPECT_EQ(photon["mis"], "default");
  EXPECT_TRUE(photon.contains("environment"));
}

// A value copied from one settings block to another, through the table alone, is what the
// JSON then reports: the accessors of every setting point at the field they name.
TEST(SettingTable, CopyMovesExactlyOneSetting) {
  for (const SettingSpec& spec : settingTable()) {
    SessionSettings from = photonSettings(), to = photonSettings();
    if (!spec.field) {
      ASSERT_TRUE(spec.word.set(from, spec.words.back())) << spec.key;
    } else if (numeric(spec)) {
      setNumber(spec, from, spec.min + (spec.minOpen ? 1 : 2));
    } else if (const SettingField f = spec.field(from); std::holds_alternative<bool*>(f)) {
      *std::get<bool*>(f) = !*std::get<bool*>(f);
    } else {
      *std::get<std::string*>(f) = "changed";
    }
    const nlohmann::json before = everySettingJson(to);
    copySetting(spec, from, to);
    const nlohmann::json after = everySettingJson(to);
    EXPECT_EQ(after[spec.key], settingValue(spec, from)) << spec.key;
    EXPECT_NE(after[spec.key], before[spec.key]) << spec.key << ": the test changed nothing";
    for (const auto& [key, value] : before.items()) {
      if (key == spec.key) continue;
      EXPECT_EQ(after[key], value) << spec.key << " moved " << key;
    }
  }
}

// Validation is the table's ranges: a value just outside a bound is refused in one line naming
// the setting's label and flag; the bound itself (or just inside an open one) is accepted by the
// session and by the photon integrator's own check, so the two cannot disagree at the ends.
TEST(SettingTable, ValidationRefusesJustOutsideEveryRangeAndAcceptsItsEnds) {
  EXPECT_EQ(validateSessionSettings(photonSettings()), "");
  for (const SettingSpec& spec : settingTable()) {
    if (!numeric(spec)) continue;
    const bool integer = [&] {
      SessionSettings s;
      const SettingField f = spec.field(s);
      return std::holds_alternative<int*>(f) || std::holds_alternative<uint64_t*>(f);
    }();
    const double step = integer ? 1.0 : 1e-3 * std::max(1e-3, std::fabs(spec.min));
    // Lower end.
    SessionSettings s = photonSettings();
    const double inside = spec.minOpen ? spec.min + step : spec.min;
    setNumber(spec, s, inside);
    keepMutationsOrdered(spec, s);
    if (spec.key == "width" || spec.key == "height" || spec.key == "threads") {
      // Size and thread count are also bounded by memory: checked at a size that fits.
    } else {
      EXPECT_EQ(validateSessionSettings(s), "") << spec.key << " = " << inside;
    }
    const bool unsignedZero = spec.min == 0.0 && [&] {
      SessionSettings t;
      return std::holds_alternative<uint64_t*>(spec.field(t));
    }();
    if (!unsignedZero) {
      SessionSettings out = photonSettings();
      setNumber(spec, out, spec.minOpen ? spec.min : spec.min - step);
      const std::string problem = validateSessionSettings(out);
      EXPECT_NE(problem.find(std::string(spec.flag)), std::string::npos)
          << spec.key << ": " << problem;
      EXPECT_EQ(problem.find('\n'), std::string::npos);
    }
    // Upper end, where the range has one.
    if (spec.max >= 1e29 || spec.max >= 1e18) continue;
    SessionSettings hi = photonSettings();
    setNumber(spec, hi, spec.maxOpen ? spec.max - step : spec.max);
    keepMutationsOrdered(spec, hi);
    if (spec.key == "width" || spec.key == "height") {
      // 16384 wide at 32 high fits in memory; the check below is the range alone.
      EXPECT_EQ(checkSettingRange(spec, hi), "") << spec.key;
    } else if (spec.key != "threads") {
      EXPECT_EQ(validateSessionSettings(hi), "") << spec.key;
    }
    SessionSettings over = photonSettings();
    setNumber(spec, over, spec.maxOpen ? spec.max : spec.max + step);
    const std::string problem = validateSessionSettings(over);
    EXPECT_NE(problem.find(std::string(spec.flag)), std::string::npos)
        << spec.key << ": " << problem;
  }
}

TEST(SettingTable, WordsAreCheckedByName) {
  for (const SettingSpec& spec : settingTable()) {
    if (spec.field) continue;
    SessionSettings s = photonSettings();
    EXPECT_FALSE(spec.word.set(s, "no-such-word")) << spec.key;
    for (std::string_view w : spec.words) {
      ASSERT_TRUE(spec.word.set(s, w)) << spec.key << " " << w;
      EXPECT_EQ(spec.word.get(s), w);
      EXPECT_EQ(checkSettingRange(spec, s), "");
    }
  }
  SessionSettings s = photonSettings();
  s.method = "bogus";
  EXPECT_NE(validateSessionSettings(s).find("--method"), std::string::npos);
}

// An executable's own table (quartet-bench's kind: lists of numbers and of words) is checked by
// the same machinery: every entry of a list against the range or the words, named by label and
// flag; its JSON holds each setting by key.
struct ListOptions {
  std::vector<int> sizes{16, 32};
  std::vector<std::string> methods{"sppm"};
};

TEST(SettingTable, AnExecutablesListsAreCheckedEntryByEntry) {
  static const SettingSpecOf<ListOptions> table[] = {
      {.key = "sizes",
       .flag = "--sizes",
       .label = "sizes",
       .help = "sizes",
       .min = 1,
       .max = 64,
       .field = [](ListOptions& o) -> SettingField { return &o.sizes; }},
      {.key = "methods",
       .flag = "--methods",
       .label = "methods",
       .help = "methods",
       .field = [](ListOptions& o) -> SettingField { return &o.methods; },
       .words = findSetting("method")->words},
  };
  const std::span<const SettingSpecOf<ListOptions>> spans(table);
  ListOptions o;
  EXPECT_EQ(checkSettingRanges(spans, o), "");
  EXPECT_EQ(settingsJsonOf(spans, o), (nlohmann::json{{"sizes", {16, 32}}, {"methods", {"sppm"}}}));
  EXPECT_EQ(settingText(table[0], o), "16,32");
  o.sizes = {16, 65};
  EXPECT_EQ(checkSettingRanges(spans, o), "sizes (--sizes) must be in [1, 64], not 65");
  o.sizes = {0};
  EXPECT_EQ(checkSettingRanges(spans, o), "sizes (--sizes) must be in [1, 64], not 0");
  o.sizes = {1, 64};
  o.methods = {"pt", "mlt"};
  const std::string problem = checkSettingRanges(spans, o);
  EXPECT_EQ(problem.rfind("unknown methods (--methods) 'mlt' (pt, sppm", 0), 0u) << problem;
}

}  // namespace
}  // namespace quartet

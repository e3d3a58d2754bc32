// The environment as a scene-tier edit: a change re-lights the loaded scene without
// reading its glTF again (the scene generation stays), a new integrator renders the brighter
// image, and a map that cannot be read is logged and leaves the previous lighting in place.
#include <gtest/gtest.h>

#include "session/render_session.h"
#include "session_test_util.h"

namespace quartet {
namespace {

using test::tinySettings;

double imageMean(const SessionFrame& f) {
  double s = 0;
  for (float v : f.image.rgb) s += v;
  return s / f.image.rgb.size();
}

bool logged(const SessionLog& log, const std::string& text, LogLevel level) {
  std::vector<LogLine> lines;
  log.linesAfter(0, &lines);
  for (const LogLine& l : lines)
    if (l.level == level && l.text.find(text) != std::string::npos) return true;
  return false;
}

TEST(EnvironmentEdit, RelightsTheLoadedSceneAndKeepsItOnABadMap) {
  SessionLog log(false);
  SessionSettings settings = tinySettings();
  settings.method = "pt";
  RenderSession session(settings, {}, &log);
  ASSERT_TRUE(session.runOnce());
  const double unlit = imageMean(*session.frames().latest());
  const uint64_t scenes = session.sceneGeneration(), builds = session.integratorGeneration();

  // The Cornell box is closed to the sky except through its open front: a bright constant sky
  // lights it through the opening and is seen around it.
  session.post(makeEdit(EditTier::Scene, "environment", [](SessionSettings& s, DisplaySettings&) {
    s.environment.color = vec3(4.f);
  }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.sceneGeneration(), scenes) << "the glTF was not read again";
  EXPECT_GT(session.integratorGeneration(), builds);
  EXPECT_TRUE(logged(log, "environment: constant (4, 4, 4)", LogLevel::Info));
  const auto lit = session.frames().latest();
  EXPECT_NE(lit->stats.effects.find("environment-light"), std::string::npos) << lit->stats.effects;
  EXPECT_FALSE(lit->stats.environment.empty());
  EXPECT_GT(imageMean(*lit), unlit * 1.2);

  session.post(makeEdit(EditTier::Scene, "environment", [](SessionSettings& s, DisplaySettings&) {
    s.environment.file = "/nonexistent/sky.exr";
  }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_TRUE(logged(log, "/nonexistent/sky.exr: environment map not found", LogLevel::Error));
  EXPECT_TRUE(session.settings().environment.file.empty()) << "the previous environment stays";
  EXPECT_EQ(session.settings().environment.color, std::optional<vec3>(vec3(4.f)));
  ASSERT_TRUE(session.runOnce());
  EXPECT_NE(session.frames().latest()->stats.effects.find("environment-light"), std::string::npos);

  // None again: the scene's own light only.
  session.post(makeEdit(EditTier::Scene, "environment", [](SessionSettings& s, DisplaySettings&) {
    s.environment = EnvironmentSettings{};
  }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.frames().latest()->stats.effects.find("environment-light"), std::string::npos);
  EXPECT_EQ(session.sceneGeneration(), scenes);
}

}  // namespace
}  // namespace quartet

#include "session/render_session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "io/exr_io.h"
#include "io/png_io.h"
#include "session_test_util.h"

namespace quartet {
namespace {

using test::tinySettings;

uint64_t iterationsOf(RenderSession& s) {
  return s.frames().latest()->stats.iterations;
}

TEST(RenderSession, LoadsOnFirstTurnAndPublishesEveryIteration) {
  SessionLog log(false);
  RenderSession session(tinySettings(), {}, &log);
  EXPECT_FALSE(session.sceneLoaded());
  EXPECT_FALSE(session.frames().takeIfNew());
  ASSERT_TRUE(session.runOnce());
  EXPECT_TRUE(session.sceneLoaded());
  auto frame = session.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->stats.iterations, 1u);
  EXPECT_EQ(frame->image.width, 24);
  EXPECT_EQ(frame->image.rgb.size(), 24u * 24u * 3u);
  EXPECT_EQ(frame->radius.size(), 24u * 24u);
  EXPECT_FALSE(session.frames().takeIfNew()) << "the flag is cleared by taking the frame";
  ASSERT_TRUE(session.runOnce());
  frame = session.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->stats.iterations, 2u);
  EXPECT_EQ(frame->stats.history.seconds.size(), 2u);
  EXPECT_GT(frame->stats.photon.lightPaths, 0u);
}

TEST(RenderSession, EachTierCostsWhatArchitectureSays) {
  SessionLog log(false);
  RenderSession session(tinySettings(), {}, &log);
  ASSERT_TRUE(session.runOnce());
  ASSERT_TRUE(session.runOnce());
  const uint64_t generation = session.integratorGeneration();
  EXPECT_EQ(session.sceneGeneration(), 1u);

  // Display: no reset, the estimate keeps refining.
  session.post(makeEdit(EditTier::Display, "exposure",
                        [](SessionSettings&, DisplaySettings& d) { d.exposureStops = 2.f; }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.display().exposureStops, 2.f);
  EXPECT_EQ(session.integratorGeneration(), generation);
  EXPECT_EQ(iterationsOf(session), 3u);

  // Proposal: applied to the running chains from the next iteration, no reset
  // (PhotonIntegrator::applyProposalSettings).
  session.post(
      makeEdit(EditTier::Proposal, "target acceptance",
               [](SessionSettings& s, DisplaySettings&) { s.photon.targetAcceptance = 0.4f; }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.settings().photon.targetAcceptance, 0.4f);
  EXPECT_EQ(session.frames().latest()->stats.settings.photon.targetAcceptance, 0.4f);
  EXPECT_EQ(session.integratorGeneration(), generation);
  EXPECT_EQ(iterationsOf(session), 4u);

  // Estimator: reset.
  ASSERT_TRUE(session.runOnce());
  session.post(makeEdit(EditTier::Estimator, "method",
                        [](SessionSettings& s, DisplaySettings&) { s.method = "sppm"; }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.integratorGeneration(), generation + 1);
  EXPECT_EQ(session.frames().latest()->stats.photon.method, "sppm");
  EXPECT_EQ(iterationsOf(session), 1u);
  EXPECT_EQ(session.sceneGeneration(), 1u);

  // Scene, camera move: new camera, reset, the scene is not reloaded.
  const vec3 before = session.cameraRig().camera.position;
  session.post(makeCameraEdit({CameraMove::Kind::Orbit, 0.3f, 0.f}));
  ASSERT_TRUE(session.runOnce());
  EXPECT_GT(glm::length(session.cameraRig().camera.position - before), 1e-3f);
  EXPECT_EQ(session.integratorGeneration(), generation + 2);
  EXPECT_EQ(session.sceneGeneration(), 1u);

  // Scene, resolution and reload: the scene is read again.
  SessionEdit reload = makeEdit(EditTier::Scene, "resolution",
                                [](SessionSettings& s, DisplaySettings&) { s.photon.width = 16; });
  reload.reloadScene = true;
  session.post(reload);
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.sceneGeneration(), 2u);
  EXPECT_EQ(session.frames().latest()->image.width, 16);

  const auto& applied = session.appliedEdits();
  EXPECT_EQ(applied[0], 1u);
  EXPECT_EQ(applied[1], 1u);
  EXPECT_EQ(applied[2], 1u);
  EXPECT_EQ(applied[3], 3u);  // initial load, camera, resolution
}

TEST(RenderSession, RefusesAnInvalidEditAndKeepsRendering) {
  SessionLog log(false);
  RenderSession session(tinySettings(), {}, &log);
  ASSERT_TRUE(session.runOnce());
  session.post(makeEdit(EditTier::Estimator, "alpha",
                        [](SessionSettings& s, DisplaySettings&) { s.photon.alpha = 2.0; }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.settings().photon.alpha, 0.7);
  EXPECT_EQ(iterationsOf(session), 2u) << "a refused edit resets nothing";
  std::vector<LogLine> lines;
  log.linesAfter(0, &lines);
  bool refused = false;
  for (const LogLine& l : lines) refused = refused || l.text.find("refused") != std::string::npos;
  EXPECT_TRUE(refused);
}

// The GUI's Settings panel re-reads appliedSettings() after a refusal, so the copy must hold the
// kept value, and the version must rise although nothing was applied.
TEST(RenderSession, AppliedSettingsKeepTheValueARefusedEditWouldHaveChanged) {
  SessionLog log(false);
  RenderSession session(tinySettings(), {}, &log);
  ASSERT_TRUE(session.runOnce());
  const uint64_t before = session.appliedSettingsVersion();
  session.post(makeEdit(EditTier::Estimator, "alpha",
                        [](SessionSettings& s, DisplaySettings&) { s.photon.alpha = 2.0; }));
  EXPECT_TRUE(session.editsPending());
  ASSERT_TRUE(session.runOnce());
  EXPECT_FALSE(session.editsPending());
  EXPECT_GT(session.appliedSettingsVersion(), before);
  EXPECT_EQ(session.appliedSettings().photon.alpha, 0.7);
  session.post(makeEdit(EditTier::Estimator, "alpha",
                        [](SessionSettings& s, DisplaySettings&) { s.photon.alpha = 0.5; }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.appliedSettings().photon.alpha, 0.5);
}

TEST(RenderSession, BadSceneIsLoggedAndNothingRuns) {
  SessionLog log(false);
  SessionSettings s = tinySettings();
  s.scenePath = "/nonexistent/scene.gltf";
  RenderSession session(s, {}, &log);
  EXPECT_FALSE(session.runOnce());
  EXPECT_FALSE(session.sceneLoaded());
  std::vector<LogLine> lines;
  log.linesAfter(0, &lines);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().level, LogLevel::Error);
}

TEST(RenderSession, PauseStepAndBudget) {
  SessionLog log(false);
  SessionSettings s = tinySettings("sppm");
  s.budgetIterations = 3;
  RenderSession session(s, {}, &log);
  session.setPaused(true);
  EXPECT_FALSE(session.runOnce()) << "paused: loads but does not iterate";
  session.requestStep();
  EXPECT_TRUE(session.runOnce());
  EXPECT_FALSE(session.runOnce());
  session.setPaused(false);
  EXPECT_TRUE(session.runOnce());
  EXPECT_TRUE(session.runOnce());
  EXPECT_FALSE(session.runOnce()) << "budget of 3 iterations reached";
  EXPECT_TRUE(session.frames().latest()->stats.budgetReached);
  session.post(makeEdit(EditTier::Display, "budget",
                        [](SessionSettings& st, DisplaySettings&) { st.budgetIterations = 4; }));
  EXPECT_TRUE(session.runOnce()) << "a raised budget continues the render without a reset";
  EXPECT_EQ(iterationsOf(session), 4u);
}

TEST(RenderSession, PathTracerRunsThroughTheSameLoop) {
  SessionLog log(false);
  RenderSession session(tinySettings("pt"), {}, &log);
  ASSERT_TRUE(session.runOnce());
  ASSERT_TRUE(session.runOnce());
  const auto frame = session.frames().latest();
  EXPECT_EQ(frame->stats.iterations, 2u);
  EXPECT_EQ(frame->sampleCount[0], 2.f);
  double sum = 0.0;
  for (float v : frame->image.rgb) sum += v;
  EXPECT_GT(sum, 0.0);
}

TEST(RenderSession, SnapshotWritesExrPngAndJsonWithStats) {
  const auto dir = test::freshTempDir("snapshot");
  SessionLog log(false);
  SessionSettings s = tinySettings();
  s.snapshotFolder = dir.string();
  RenderSession session(s, {}, &log);
  session.requestSnapshot();
  session.runOnce();  // loads and iterates; the snapshot request came first
  EXPECT_EQ(session.snapshotsWritten(), 0u) << "nothing published yet: refused";
  session.requestSnapshot();
  session.requestSnapshot();  // same second, same iteration: a second name, not an overwrite
  session.runOnce();
  EXPECT_EQ(session.snapshotsWritten(), 2u);
  const OutputSet& out = session.lastSnapshot();
  ASSERT_TRUE(std::filesystem::exists(out.exr));
  EXPECT_NE(out.exr.filename().string().find("cornell-box-fourchain-"), std::string::npos);
  const Image exr = readExr(out.exr);
  EXPECT_EQ(exr.width, 24);
  const DisplayImage png = readPng(out.png);
  EXPECT_EQ(png.width, 24);
  std::ifstream in(out.json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["stats"]["iterations"], 1);
  EXPECT_TRUE(j["stats"].contains("chains"));
  EXPECT_EQ(j["settings"]["method"], "fourchain");
  EXPECT_EQ(j["viewer"]["snapshot"], "manual");
  // The viewer-only settings (snapshots, autosave) are the snapshot's, not the render's.
  EXPECT_EQ(j["viewer"]["snapshotFolder"], dir.string());
  EXPECT_EQ(j["viewer"]["autosaveIterations"], 0);
  EXPECT_FALSE(j["settings"].contains("snapshotFolder"));
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 6u);
  std::filesystem::remove_all(dir);
}

TEST(RenderSession, AutosaveEveryNIterations) {
  const auto dir = test::freshTempDir("autosave");
  SessionLog log(false);
  SessionSettings s = tinySettings("sppm");
  s.snapshotFolder = dir.string();
  s.autosaveIterations = 2;
  RenderSession session(s, {}, &log);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.snapshotsWritten(), 2u);
  std::filesystem::remove_all(dir);
}

TEST(RenderSession, ReferenceGivesErrorHistory) {
  const auto dir = test::freshTempDir("reference");
  SessionLog log(false);
  SessionSettings s = tinySettings("sppm");
  s.snapshotFolder = dir.string();
  RenderSession session(s, {}, &log);
  ASSERT_TRUE(session.runOnce());
  session.requestSnapshot();
  session.setPaused(true);
  session.runOnce();
  // The render's own first iteration as "reference": error falls to zero at that iteration only
  // if the metrics compare the right images; later iterations differ from it.
  session.requestReference(session.lastSnapshot().exr.string());
  session.setPaused(false);
  ASSERT_TRUE(session.runOnce());
  ASSERT_TRUE(session.runOnce());
  const auto frame = session.frames().latest();
  ASSERT_EQ(frame->stats.history.error.size(), 2u);
  EXPECT_GT(frame->stats.history.error.back().relMse, 0.0);
  EXPECT_TRUE(frame->reference);
  std::filesystem::remove_all(dir);
}

TEST(FrameExchange, TakeIfNewSeesEachPublicationOnce) {
  FrameExchange ex;
  EXPECT_FALSE(ex.takeIfNew());
  auto f = std::make_shared<SessionFrame>();
  f->sequence = 7;
  ex.publish(f);
  auto got = ex.takeIfNew();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->sequence, 7u);
  EXPECT_FALSE(ex.takeIfNew());
  EXPECT_EQ(ex.latest()->sequence, 7u);
}

}  // namespace
}  // namespace quartet

// The session with its render thread running while another thread (the GUI's role) posts
// random edits of every tier, pauses, steps, snapshots and reads frames. Build with
// -fsanitize=thread to check for races (see the report in tests/session/README.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <future>
#include <random>

#include "session/render_thread.h"
#include "session_test_util.h"

namespace quartet {
namespace {

using Clock = std::chrono::steady_clock;

TEST(RenderSessionThreads, DisplayEditsNeverResetWhileRendering) {
  SessionLog log(false);
  RenderSession session(test::tinySettings("sppm"), {}, &log);
  RenderThread thread(session);
  // Wait for the first frame without blocking on the render thread.
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  std::shared_ptr<const SessionFrame> first;
  while (!first && Clock::now() < deadline) {
    first = session.frames().takeIfNew();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(first);
  for (int i = 0; i < 500; ++i)
    session.post(makeEdit(EditTier::Display, "",
                          [i](SessionSettings&, DisplaySettings& d) { d.exposureStops = i % 7; }));
  uint64_t lastIterations = first->stats.iterations;
  std::shared_ptr<const SessionFrame> latest = first;
  while (latest->stats.appliedEdits[0] < 500 && Clock::now() < deadline) {
    if (auto f = session.frames().takeIfNew()) {
      EXPECT_EQ(f->stats.integratorGeneration, first->stats.integratorGeneration);
      EXPECT_GT(f->stats.iterations, lastIterations);
      lastIterations = f->stats.iterations;
      latest = f;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(latest->stats.appliedEdits[0], 500u);
}

// Thousands of random edits of every tier, with pause/step/snapshot requests mixed in. Passes
// when: the render thread stops within a deadline (no deadlock), every accepted edit is counted
// in its tier, the final settings are the last values posted, and each published frame's image
// matches the resolution its own stats report (a frame is never a mix of two iterations).
TEST(RenderSessionThreads, RandomEditsOfEveryTierWhileRendering) {
  const auto dir = test::freshTempDir("threads");
  SessionLog log(false);
  SessionSettings settings = test::tinySettings("sppm");
  settings.photon.photonsPerIteration = 500;
  settings.photon.seedCandidates = 500;
  settings.photon.width = settings.photon.height = 12;
  settings.snapshotFolder = dir.string();
  auto session = std::make_unique<RenderSession>(settings, DisplaySettings{}, &log);
  std::array<uint64_t, kEditTierCount> posted{};
  posted[3] = 1;  // the initial load
  std::mt19937 rng(12345);
  int lastWidth = 12;
  float lastExposure = 0.f, lastAcceptance = 0.234f;
  std::string lastMethod = "sppm";
  uint64_t framesSeen = 0;
  {
    RenderThread thread(*session);
    const auto start = Clock::now();
    for (int i = 0; i < 3000; ++i) {
      const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
      if (kind <= 2) {
        const float e = float(i % 13) - 6.f;
        session->post(makeEdit(EditTier::Display, "",
                               [e](SessionSettings&, DisplaySettings& d) { d.exposureStops = e; }));
        lastExposure = e;
        ++posted[0];
      } else if (kind <= 4) {
        const float a = 0.1f + 0.01f * float(i % 50);
        session->post(makeEdit(EditTier::Proposal, "", [a](SessionSettings& s, DisplaySettings&) {
          s.photon.targetAcceptance = a;
        }));
        lastAcceptance = a;
        ++posted[1];
      } else if (kind <= 6) {
        const std::string m = (i % 3 == 0) ? "rapt" : (i % 3 == 1) ? "fourchain" : "sppm";
        session->post(makeEdit(EditTier::Estimator, "",
                               [m](SessionSettings& s, DisplaySettings&) { s.method = m; }));
        lastMethod = m;
        ++posted[2];
      } else if (kind == 7) {
        session->post(makeCameraEdit({CameraMove::Kind::Orbit, 0.01f, 0.005f}));
        ++posted[3];
      } else if (kind == 8) {
        const int w = 8 + i % 9;
        session->post(makeEdit(EditTier::Scene, "",
                               [w](SessionSettings& s, DisplaySettings&) { s.photon.width = w; }));
        lastWidth = w;
        ++posted[3];
      } else {
        const int r = i % 4;
        if (r == 0) session->setPaused(true);
        if (r == 1) session->setPaused(false);
        if (r == 2) session->requestStep();
        if (r == 3 && i % 200 == 3) session->requestSnapshot();
      }
      if (auto f = session->frames().takeIfNew()) {
        ++framesSeen;
        EXPECT_EQ(f->image.width, f->stats.settings.photon.width);
        EXPECT_EQ(f->image.rgb.size(), 3 * f->image.pixelCount());
      }
      // What the Settings panel reads each GUI frame (ui::syncAppliedSettings).
      if (!session->editsPending()) {
        const SessionSettings applied = session->appliedSettings();
        EXPECT_GE(applied.photon.width, 1);
      }
      if (i % 16 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
    session->setPaused(false);
    // A slow build (sanitizers, a loaded machine) may not finish an iteration between the
    // storm's scene edits; once they stop, a frame must come (bounded wait, 30 s).
    for (int k = 0; k < 3000 && framesSeen == 0; ++k) {
      if (session->frames().takeIfNew()) {
        ++framesSeen;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    // Let the last edits land, then stop; the destructor joins (a deadlock would hang here and
    // CTest's timeout would fail the test).
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 50.0);
  }
  // The render thread has stopped: drain what it did not reach.
  session->setPaused(true);
  session->runOnce();
  EXPECT_EQ(session->appliedEdits(), posted);
  EXPECT_EQ(session->settings().photon.width, lastWidth);
  EXPECT_EQ(session->settings().photon.targetAcceptance, lastAcceptance);
  EXPECT_EQ(session->settings().method, lastMethod);
  EXPECT_EQ(session->display().exposureStops, lastExposure);
  EXPECT_GT(framesSeen, 0u);
  session.reset();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace quartet

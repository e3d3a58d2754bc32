// A session whose iteration would take hours (10^8 light paths at 24²): the render
// thread still publishes running estimates, a snapshot is written from one of them, a camera
// edit cancels the iteration and restarts, and a stop ends the thread. Nothing here measures
// time: each wait is a generous bound that only a broken session reaches (an iteration itself
// would take far longer).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "session_test_util.h"

namespace quartet {
namespace {

using namespace test;
using Clock = std::chrono::steady_clock;

template <class Condition>
bool waitFor(Condition&& c, double seconds = 60.0) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (c()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return c();
}

TEST(LongIteration, RunningFramesSnapshotsCancelAndStop) {
  const auto dir = freshTempDir("long-iteration");
  SessionLog log(false);
  SessionSettings s = tinySettings("fourchain");
  s.photon.photonsPerIteration = 100000000;
  s.photon.radiusScale = 2.f;  // straight to the light pass
  s.snapshotFolder = dir.string();
  RenderSession session(s, {}, &log);
  std::thread render([&] { session.run(); });

  auto runningFrame = [&] {
    auto f = session.frames().latest();
    return f && f->stats.running && !f->stats.directOnly;
  };
  ASSERT_TRUE(waitFor(runningFrame)) << "no running estimate published";
  const auto first = session.frames().latest();
  EXPECT_EQ(first->stats.iterations, 0u);
  EXPECT_GT(first->stats.inFlight, 0.0);
  EXPECT_GE(first->stats.firstImageSeconds, 0.0);
  EXPECT_EQ(first->image.rgb.size(), 24u * 24u * 3u);
  // Estimates keep coming while the iteration runs.
  ASSERT_TRUE(waitFor([&] { return session.frames().latest()->sequence > first->sequence + 2; }));

  // A snapshot of the running estimate, while the iteration is still far from done.
  session.requestSnapshot();
  ASSERT_TRUE(waitFor([&] { return session.snapshotsWritten() == 1; })) << "snapshot not written";
  std::ifstream in(session.lastSnapshot().json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["stats"]["session"]["runningEstimate"].get<bool>());
  EXPECT_GT(j["stats"]["session"]["inFlight"].get<double>(), 0.0);
  EXPECT_LT(j["stats"]["session"]["inFlight"].get<double>(), 0.5);

  // A camera move resets: the iteration in flight is cancelled and a new integrator starts.
  const uint64_t generation = first->stats.integratorGeneration;
  session.post(makeCameraEdit({CameraMove::Kind::Orbit, 0.1f, 0.f}));
  ASSERT_TRUE(waitFor([&] {
    auto f = session.frames().latest();
    return f->stats.integratorGeneration > generation && f->stats.running;
  })) << "the camera edit did not restart the render";

  session.requestStop();
  render.join();  // returns only if the stop cancels the iteration
  EXPECT_EQ(session.frames().latest()->stats.iterations, 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace quartet

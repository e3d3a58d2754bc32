// The per-chain contribution view: the frame carries the chain image the display asks for, only
// then, for the chains the method runs, and a paused session republishes its frame with it.
#include <gtest/gtest.h>

#include <cmath>

#include "session/render_session.h"
#include "session_test_util.h"

namespace quartet {
namespace {

using test::tinySettings;

double mass(const Image& image) {
  double sum = 0.0;
  for (float v : image.rgb) sum += v;
  return sum;
}

TEST(ChainView, PublishesTheSelectedChainAndSwitchesBack) {
  SessionLog log(false);
  RenderSession session(tinySettings(), {}, &log);
  ASSERT_TRUE(session.runOnce());
  ASSERT_TRUE(session.runOnce());
  auto frame = session.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->chainView, kEstimateView);
  EXPECT_TRUE(frame->chainImage.rgb.empty()) << "no chain image unless the display asks";
  const uint64_t generation = session.integratorGeneration();

  session.setChainView(1);
  ASSERT_TRUE(session.runOnce());
  frame = session.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->chainView, 1);
  EXPECT_EQ(frame->chainImage.width, frame->image.width);
  EXPECT_EQ(frame->chainImage.height, frame->image.height);
  ASSERT_EQ(frame->chainImage.rgb.size(), frame->image.rgb.size());
  EXPECT_GT(mass(frame->chainImage), 0.0) << "L1 contributes in the Cornell box";
  EXPECT_NE(frame->chainImage.rgb, frame->image.rgb);
  EXPECT_EQ(&frame->shownImage(1), &frame->chainImage);
  EXPECT_EQ(&frame->shownImage(kEstimateView), &frame->image) << "the estimate shows at once";
  EXPECT_EQ(session.integratorGeneration(), generation) << "a display setting: no reset";
  EXPECT_EQ(frame->stats.iterations, 3u);

  session.setChainView(kEstimateView);
  ASSERT_TRUE(session.runOnce());
  frame = session.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->chainView, kEstimateView);
  EXPECT_TRUE(frame->chainImage.rgb.empty());
  EXPECT_EQ(&frame->shownImage(kEstimateView), &frame->image);
  EXPECT_EQ(session.integratorGeneration(), generation);
}

TEST(ChainView, PausedSessionRepublishesAndChainsSumToThePhotonTerm) {
  // With direct light through photons the camera pass adds only emission seen directly, so at
  // every pixel that sees no emitter the estimate is exactly the sum of the four chain images
  // (tests/integrator/reduction_test.cpp checks the same identity on the integrator); elsewhere the
  // difference is that emission, never negative. The tolerance covers float rounding of the
  // four double sums, relative 1e-5.
  SessionLog log(false);
  SessionSettings settings = tinySettings();
  settings.photon.direct = DirectLight::Photons;
  RenderSession session(settings, {}, &log);
  // Chain images are kept only while a chain view is on (they cost memory): on from the start.
  session.setChainView(0);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(session.runOnce());
  session.setPaused(true);
  session.setChainView(kEstimateView);
  EXPECT_FALSE(session.runOnce());
  const auto estimate = session.frames().takeIfNew();
  ASSERT_TRUE(estimate);
  std::vector<double> sum(estimate->image.rgb.size(), 0.0);
  for (int c = 0; c < kChainCount; ++c) {
    session.setChainView(c);
    EXPECT_FALSE(session.runOnce()) << "paused: no iteration";
    const auto frame = session.frames().takeIfNew();
    ASSERT_TRUE(frame) << "the paused session republishes for chain " << c;
    EXPECT_EQ(frame->chainView, c);
    EXPECT_EQ(frame->stats.iterations, 3u);
    EXPECT_EQ(frame->image.rgb, estimate->image.rgb) << "the same iteration's estimate";
    ASSERT_EQ(frame->chainImage.rgb.size(), sum.size());
    EXPECT_GT(mass(frame->chainImage), 0.0) << "chain " << c;
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += frame->chainImage.rgb[i];
  }
  size_t exact = 0;
  const size_t values = sum.size();
  for (size_t i = 0; i < values; ++i) {
    const double total = estimate->image.rgb[i];
    const double tolerance = 1e-5 * std::abs(total) + 1e-7;
    EXPECT_GE(total - sum[i], -tolerance) << i;
    if (std::abs(total - sum[i]) <= tolerance) ++exact;
  }
  // The light covers a small part of the view: most pixels see no emitter.
  EXPECT_GT(exact, values / 2);
  EXPECT_FALSE(session.runOnce());
  EXPECT_FALSE(session.frames().takeIfNew()) << "nothing changed: nothing republished";
}

TEST(ChainView, NoChainImageForAChainTheMethodSkipsOrForThePathTracer) {
  SessionLog log(false);
  RenderSession rapt(tinySettings("rapt"), {}, &log);  // L0 and L1 only
  // A display edit carries the view as well as setChainView.
  rapt.post(makeEdit(EditTier::Display, "chain view",
                     [](SessionSettings&, DisplaySettings& d) { d.chainView = 2; }));
  ASSERT_TRUE(rapt.runOnce());
  EXPECT_EQ(rapt.display().chainView, 2);
  auto frame = rapt.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->chainView, kEstimateView) << "rapt does not run L2";
  EXPECT_EQ(&frame->shownImage(2), &frame->image);
  rapt.setChainView(1);
  ASSERT_TRUE(rapt.runOnce());
  frame = rapt.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->chainView, 1);

  RenderSession pt(tinySettings("pt"), {}, &log);
  pt.setChainView(0);
  ASSERT_TRUE(pt.runOnce());
  frame = pt.frames().takeIfNew();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->chainView, kEstimateView) << "the path tracer has no chains";
  EXPECT_TRUE(frame->chainImage.rgb.empty());
}

}  // namespace
}  // namespace quartet

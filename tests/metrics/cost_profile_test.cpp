// The cost sampler (metrics/cost_profile.h): CPU-time samples land in the component the running
// thread marked, in the side that was current, and outside the light pass in the phase.
#include "metrics/cost_profile.h"

#include <gtest/gtest.h>

#include <ctime>

namespace quartet {
namespace {

// Burns `seconds` of this thread's CPU time (so the test holds on a loaded machine too).
double spin(double seconds) {
  const std::clock_t start = std::clock();
  volatile double x = 1.0;
  while (double(std::clock() - start) / CLOCKS_PER_SEC < seconds) x = x * 1.0000001 + 1e-9;
  return x;
}

uint64_t total(const CostSamples& s) {
  uint64_t n = 0;
  for (uint64_t v : s) n += v;
  return n;
}

// A 1 ms timer over 0.3 s of CPU: the kernel's tick bounds the rate (HZ = 250 here: 75
// samples; HZ = 100 would give 30), so at least 25 each, and the marked component must take
// nearly all of a side's samples (the only other work is the loop's own).
TEST(CostSampler, SamplesGoToTheMarkedComponentOfTheCurrentSide) {
  ASSERT_TRUE(startCostSampler());
  EXPECT_FALSE(startCostSampler());  // one at a time
  markPhase(CostComponent::LightPass);
  setCostSide(3);
  markCost(CostComponent::Trace);
  spin(0.3);
  setCostSide(5);
  markCost(CostComponent::Gather);
  spin(0.3);
  markPhase(CostComponent::CameraPass);  // outside the light pass the phase wins
  spin(0.3);
  setCostSide(-1);
  spin(0.05);  // counted nowhere
  stopCostSampler();
  markPhase(CostComponent::Other);

  const CostSamples three = costSamples(3), five = costSamples(5);
  EXPECT_GE(three[int(CostComponent::Trace)], 25u);
  EXPECT_GE(three[int(CostComponent::Trace)], 95 * total(three) / 100);
  EXPECT_GE(five[int(CostComponent::Gather)], 25u);
  EXPECT_GE(five[int(CostComponent::CameraPass)], 25u);
  EXPECT_EQ(five[int(CostComponent::Gather)] + five[int(CostComponent::CameraPass)], total(five));
  EXPECT_EQ(total(costSamples(0)), 0u);
  EXPECT_EQ(total(costSamples(kCostSides)), 0u);  // out of range: nothing
}

TEST(CostSampler, EveryComponentHasAName) {
  for (int c = 0; c < kCostComponents; ++c) {
    if (c == int(CostComponent::Other)) continue;
    EXPECT_STRNE(costComponentName(static_cast<CostComponent>(c)), "other")
        << c << " (only Other is called other)";
  }
}

}  // namespace
}  // namespace quartet

#include "bench/checkpoint_schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace quartet {
namespace {

TEST(CheckpointSchedule, LogSpacedWithExactEnds) {
  const std::vector<double> t = logSpacedCheckpoints(0.125, 16.0, 8);
  ASSERT_EQ(t.size(), 8u);
  EXPECT_EQ(t.front(), 0.125);
  EXPECT_EQ(t.back(), 16.0);
  // T / t_1 = 2^7 over 7 steps: each checkpoint doubles the previous one.
  for (std::size_t k = 1; k < t.size(); ++k) {
    EXPECT_GT(t[k], t[k - 1]);
    EXPECT_NEAR(t[k] / t[k - 1], 2.0, 1e-12);
  }
}

TEST(CheckpointSchedule, MonotoneForAwkwardRatios) {
  const std::vector<double> t = logSpacedCheckpoints(0.3, 7.7, 13);
  EXPECT_EQ(t.front(), 0.3);
  EXPECT_EQ(t.back(), 7.7);
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_GT(t[k], t[k - 1]);
}

TEST(CheckpointSchedule, SingleCheckpointIsTheBudget) {
  EXPECT_EQ(logSpacedCheckpoints(0.5, 3.0, 1), std::vector<double>{3.0});
  EXPECT_EQ(doublingFirstCheckpoint(3.0, 1), 3.0);
  EXPECT_EQ(doublingFirstCheckpoint(8.0, 4), 1.0);
}

TEST(CheckpointSchedule, FirstEqualToBudgetRepeatsIt) {
  EXPECT_EQ(logSpacedCheckpoints(2.0, 2.0, 3), (std::vector<double>{2.0, 2.0, 2.0}));
}

TEST(CheckpointSchedule, RejectsInvalidArguments) {
  EXPECT_THROW(logSpacedCheckpoints(1.0, 10.0, 0), std::invalid_argument);
  EXPECT_THROW(logSpacedCheckpoints(1.0, 0.0, 4), std::invalid_argument);
  EXPECT_THROW(logSpacedCheckpoints(1.0, -3.0, 4), std::invalid_argument);
  EXPECT_THROW(logSpacedCheckpoints(0.0, 10.0, 4), std::invalid_argument);
  EXPECT_THROW(logSpacedCheckpoints(20.0, 10.0, 4), std::invalid_argument);
  EXPECT_THROW(logSpacedCheckpoints(1.0, std::numeric_limits<double>::infinity(), 4),
               std::invalid_argument);
  EXPECT_THROW(logSpacedCheckpoints(std::nan(""), 10.0, 4), std::invalid_argument);
}

TEST(CheckpointSchedule, DueCountsCheckpointsAtOrBeforeNow) {
  const std::vector<double> t{1.0, 2.0, 4.0};
  EXPECT_EQ(checkpointsDue(t, 0.5), 0u);
  EXPECT_EQ(checkpointsDue(t, 1.0), 1u);  // "at or after t_k": reaching t_k exactly records it
  EXPECT_EQ(checkpointsDue(t, 3.9), 2u);
  EXPECT_EQ(checkpointsDue(t, 100.0), 3u);
}

}  // namespace
}  // namespace quartet

// The stopping experiment's statistics: seeds without a free slip are counted, not averaged.

#include "engine/scenario/stop_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slip {
namespace {

StopTrial Offset(double offset, bool stopped = true) {
  StopTrial t;
  t.offset = offset;
  t.stopped = stopped;
  return t;
}

TEST(StopEvaluationTest, StatisticsLeaveOutSeedsWithoutASlip) {
  // offsets +2, -4, +6 on slipping seeds; a large one on a seed that never slips is left out
  const std::vector<StopTrial> trials = {Offset(2.0), Offset(-4.0), Offset(100.0, false), Offset(6.0, false)};
  const std::vector<char> slips = {1, 1, 0, 1};
  const StopStats s = SummarizeStopTrials(trials, slips);
  EXPECT_EQ(s.no_slip, 1);
  EXPECT_EQ(s.stopped, 2);
  EXPECT_DOUBLE_EQ(s.mean, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.mean_abs, 4.0);
  EXPECT_DOUBLE_EQ(s.max_abs, 6.0);
  const double m = 4.0 / 3.0;
  EXPECT_NEAR(s.std, std::sqrt(((2 - m) * (2 - m) + (-4 - m) * (-4 - m) + (6 - m) * (6 - m)) / 2.0), 1e-12);
}

TEST(StopEvaluationTest, NoSlippingSeedGivesEmptyStatistics) {
  const StopStats s = SummarizeStopTrials({Offset(1.0), Offset(2.0)}, {0, 0});
  EXPECT_EQ(s.no_slip, 2);
  EXPECT_EQ(s.stopped, 0);
  EXPECT_EQ(s.mean_abs, 0.0);
}

}  // namespace
}  // namespace slip

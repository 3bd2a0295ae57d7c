// timed_stopper: closes the calibrated time after the slope, whatever the frames say.

#include "controllers/timed_stopper/timed_stopper.h"

#include <gtest/gtest.h>

#include "tests/controllers/synthetic_observations.h"

namespace slip {
namespace {

TEST(TimedStopperTest, ClosesAFixedTimeAfterTheSlope) {
  const auto obs = testing::MakeObservations({}, 400);
  TimedStopper s(StopperConfig{}, 1.25);
  s.Reset(RobotDescription{}, obs[0]);
  int stop = -1;
  for (size_t i = 1; i < obs.size() && stop < 0; ++i) {
    const Command c = s.Step(obs[i]);
    if (s.Telemetry().stop_time >= 0.0) {
      stop = static_cast<int>(i);
      EXPECT_TRUE(c.gripper_write);
      EXPECT_EQ(c.gripper_position, 255);
      EXPECT_EQ(c.gripper_speed, 255);
    }
  }
  ASSERT_GT(stop, 0);
  EXPECT_NEAR(obs[stop].time - s.procedure().slope_time(), 1.25, 1e-9);
  EXPECT_TRUE(std::isnan(s.Telemetry().estimate));
  EXPECT_EQ(s.Telemetry().phase, ControllerPhase::kStopped);
}

TEST(TimedStopperTest, FactoryAndRunTimeParameter) {
  auto c = MakeTimedStopper(ControllerParams({{"close_after_s", "2.5"}, {"close_speed", "100"}}, "t"));
  EXPECT_DOUBLE_EQ(static_cast<TimedStopper&>(*c).close_after(), 2.5);
  EXPECT_TRUE(c->SetParameter("close_after_s", "1"));
  EXPECT_TRUE(c->SetParameter("target_deg", "45"));
  EXPECT_FALSE(c->SetParameter("lookahead", "3"));
  EXPECT_DOUBLE_EQ(static_cast<TimedStopper&>(*c).close_after(), 1.0);
  EXPECT_NEAR(static_cast<TimedStopper&>(*c).config().target, M_PI / 4, 1e-12);
}

}  // namespace
}  // namespace slip

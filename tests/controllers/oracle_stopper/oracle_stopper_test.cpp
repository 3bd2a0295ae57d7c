// oracle_stopper: the only ground-truth reader; closes when the true tilt, extrapolated over the
// lead at its rate, reaches the target.

#include "controllers/oracle_stopper/oracle_stopper.h"

#include <gtest/gtest.h>

#include "tests/controllers/synthetic_observations.h"

namespace slip {
namespace {

// the world tilt of the synthetic run at tick i (in-hand angle from the start + tool rotation)
double Tilt(const Observation& o, const Observation& first) {
  return o.oracle.in_hand_angle - first.oracle.in_hand_angle + o.tool_rotation;
}

TEST(OracleStopperTest, ClosesWhenTheExtrapolatedTrueAngleReachesTheTarget) {
  testing::SyntheticRun run;
  run.oracle = true;
  const auto obs = testing::MakeObservations(run, 400);
  for (double lead : {0.0, 0.1}) {
    SCOPED_TRACE(lead);
    StopperConfig config;
    config.target = 1.0;  // [rad]
    OracleStopper s(config, lead);
    EXPECT_TRUE(s.Info().reads_oracle);
    s.Reset(RobotDescription{}, obs[0]);
    int stop = -1;
    for (size_t i = 1; i < obs.size() && stop < 0; ++i) {
      s.Step(obs[i]);
      if (s.Telemetry().stop_time >= 0.0) stop = static_cast<int>(i);
    }
    ASSERT_GT(stop, 0);
    EXPECT_NEAR(s.Telemetry().estimate, Tilt(obs[stop], obs[0]), 1e-12);
    if (lead == 0.0) {
      EXPECT_GE(Tilt(obs[stop], obs[0]), 1.0);
      EXPECT_LT(Tilt(obs[stop - 1], obs[0]), 1.0);
    } else {
      EXPECT_LT(Tilt(obs[stop], obs[0]), 1.0);  // it anticipates
      EXPECT_GT(Tilt(obs[stop], obs[0]), 0.8);
    }
  }
}

TEST(OracleStopperTest, WithoutTheOracleChannelItNeverStops) {
  const auto obs = testing::MakeObservations({}, 400);  // oracle NaN
  OracleStopper s(StopperConfig{}, 0.04);
  s.Reset(RobotDescription{}, obs[0]);
  for (size_t i = 1; i < obs.size(); ++i) EXPECT_TRUE(std::isfinite(s.Step(obs[i]).tool_rotation));
  EXPECT_LT(s.Telemetry().stop_time, 0.0);
}

}  // namespace
}  // namespace slip

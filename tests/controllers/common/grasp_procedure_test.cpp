// The grasp procedure: full grasp, wait for the release, open n units from gPO, validate, slope.

#include "controllers/common/grasp_procedure.h"

#include <gtest/gtest.h>

#include "engine/core/config_error.h"
#include "tests/controllers/synthetic_observations.h"

namespace slip {
namespace {

GraspProcedureConfig Config() {
  GraspProcedureConfig c;
  c.open_units = 9;
  c.release_wait = 0.5;
  c.settle = 0.3;
  return c;
}

TEST(GraspProcedureTest, RunsThePaperSequence) {
  const auto obs = testing::MakeObservations({}, 200);
  GraspProcedure g;
  g.Reset(Config(), obs[0]);
  // full grasp at the first tick
  Command c = g.Step(obs[1], true);
  EXPECT_TRUE(c.gripper_write);
  EXPECT_EQ(c.gripper_position, 255);
  EXPECT_EQ(c.gripper_speed, 255);
  EXPECT_EQ(c.gripper_force, 255);
  int open_tick = -1, slope_tick = -1;
  for (int i = 2; i < 200; ++i) {
    c = g.Step(obs[i], true);
    if (c.gripper_write) {
      EXPECT_EQ(open_tick, -1) << "one opening command";
      open_tick = i;
      EXPECT_EQ(c.gripper_position, 200 - 9);  // n units from gPO
      EXPECT_EQ(c.gripper_force, 255);
    }
    if (c.arm_mode == ArmMode::kToolRotation) {
      slope_tick = i;
      EXPECT_NEAR(c.tool_rotation, 10.0 * M_PI / 180.0, 1e-12);
      break;
    }
  }
  // gOBJ = 2 from 0.1 s, then 0.5 s release wait; 0.3 s settle, then 5 valid frames
  EXPECT_NEAR(open_tick * 0.01, 0.1 + 0.5, 0.011);
  EXPECT_NEAR(slope_tick * 0.01, open_tick * 0.01 + 0.3 + 0.05, 0.021);
  // the controller takes over once the wrist is at the slope (0.5 deg)
  EXPECT_EQ(g.phase(), GraspPhase::kSlope);
  int hand_over = -1;
  for (int i = slope_tick + 1; i < 200 && hand_over < 0; ++i) {
    EXPECT_EQ(g.Step(obs[i], true).arm_mode, ArmMode::kHold);
    if (g.slipping()) hand_over = i;
  }
  ASSERT_GT(hand_over, 0);
  EXPECT_NEAR(obs[hand_over].tool_rotation, 10.0 * M_PI / 180.0, 0.5 * M_PI / 180.0);
  EXPECT_GT(std::abs(obs[hand_over - 1].tool_rotation - 10.0 * M_PI / 180.0), 0.5 * M_PI / 180.0);
  slope_tick = hand_over;
  EXPECT_EQ(g.grasp_position(), 200);
  EXPECT_EQ(g.open_position(), 191);
  EXPECT_LT(g.slope_time(), obs[hand_over].time);
  // the procedure holds from here; a close ends it
  EXPECT_FALSE(g.Step(obs[slope_tick + 1], true).gripper_write);
  c = g.Close(obs[slope_tick + 2], 255, 255);
  EXPECT_EQ(c.gripper_position, 255);
  EXPECT_EQ(g.phase(), GraspPhase::kDone);
}

TEST(GraspProcedureTest, CanHandOverWhenTheSlopeIsCommanded) {
  const auto obs = testing::MakeObservations({}, 200);
  GraspProcedureConfig config = Config();
  config.hand_over_after_slope = false;
  GraspProcedure g;
  g.Reset(config, obs[0]);
  for (int i = 1; i < 200; ++i)
    if (g.Step(obs[i], true).arm_mode == ArmMode::kToolRotation) {
      EXPECT_TRUE(g.slipping());
      EXPECT_NEAR(g.slope_time(), obs[i].time, 1e-12);
      return;
    }
  ADD_FAILURE() << "no slope";
}

TEST(GraspProcedureTest, InvalidFramesRestartTheStreakAndTimeOut) {
  const auto obs = testing::MakeObservations({}, 400);
  GraspProcedureConfig config = Config();
  config.validation_timeout = 1.0;
  GraspProcedure g;
  g.Reset(config, obs[0]);
  for (int i = 1; i < 400; ++i) {
    // every fourth frame invalid: never 5 in a row
    const Command c = g.Step(obs[i], i % 4 != 0);
    EXPECT_NE(c.arm_mode, ArmMode::kToolRotation);
  }
  EXPECT_EQ(g.phase(), GraspPhase::kAborted);
  EXPECT_EQ(g.telemetry_phase(), ControllerPhase::kAborted);
}

TEST(GraspProcedureTest, AbortsWhenNothingIsGrasped) {
  testing::SyntheticRun run;
  run.grasp_at = 1e9;
  const auto obs = testing::MakeObservations(run, 300);
  GraspProcedure g;
  g.Reset(Config(), obs[0]);
  for (int i = 1; i < 300; ++i) g.Step(obs[i], true);
  EXPECT_EQ(g.phase(), GraspPhase::kAborted);
}

TEST(GraspProcedureTest, BothPadsTouchNeedsPressureOnEachPad) {
  Observation o;
  for (int k = 0; k < kFrameTaxels; ++k) o.tactile_baseline.s[k] = o.tactile.s[k] = 1000;
  EXPECT_FALSE(BothPadsTouch(o, 40.0));
  for (int k = 0; k < kTaxelsPerPad; ++k) o.tactile.s[k] = 1010;  // pad 0: 280 counts
  EXPECT_FALSE(BothPadsTouch(o, 40.0));
  o.tactile.s[kTaxelsPerPad + 3] = 1050;  // pad 1: 50 counts
  EXPECT_TRUE(BothPadsTouch(o, 40.0));
  o.tactile.s[kTaxelsPerPad + 4] = 980;   // signed: 30 counts
  EXPECT_FALSE(BothPadsTouch(o, 40.0));
}

TEST(GraspProcedureTest, ReadsItsParameters) {
  ControllerParams p({{"open_units", "7"}, {"slope_deg", "15"}, {"settle_s", "0.2"}}, "t");
  const GraspProcedureConfig c = GraspProcedureConfig::FromParams(p);
  EXPECT_EQ(c.open_units, 7);
  EXPECT_NEAR(c.slope, 15.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.settle, 0.2);
  EXPECT_THROW(GraspProcedureConfig::FromParams(ControllerParams({{"open_units", "300"}}, "t")), ConfigError);
}

}  // namespace
}  // namespace slip

// The fault-injecting decorator over the scripted fake robot: each fault as the loop will see it.

#include "engine/core/fault_injecting_robot.h"

#include <gtest/gtest.h>

#include "tests/support/scripted_robot.h"

namespace slip {
namespace {

using testing_support::MakeScript;
using testing_support::ScriptedRobot;

// frame i: taxel 0 = 1000 + i, joint 0 = 0.01 i
std::vector<Observation> Counting(int ticks) {
  return MakeScript(ticks, 100.0, [](int i, Observation& o) {
    o.tactile.s[0] = static_cast<uint16_t>(1000 + i);
    o.joint_positions[0] = 0.01 * i;
  });
}

TEST(FaultInjectingRobotTest, WithoutAPlanItPassesEverythingThrough) {
  ScriptedRobot inner(Counting(5));
  FaultInjectingRobot robot(inner, FaultPlan{});
  robot.Connect();
  Observation obs;
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
    EXPECT_DOUBLE_EQ(obs.time, 0.01 * i);
    EXPECT_TRUE(obs.tactile_fresh);
    ASSERT_EQ(robot.Write(Command::Gripper(1, 2, 3)), IoStatus::kOk);
  }
  EXPECT_EQ(robot.Read(obs), IoStatus::kFinished);
  ASSERT_EQ(inner.commands().size(), 4u);
  EXPECT_TRUE(inner.commands()[3].gripper_write);
  EXPECT_EQ(robot.Describe().tick_rate_hz, inner.Describe().tick_rate_hz);
}

TEST(FaultInjectingRobotTest, AStaleStateRepeatsTheLastObservationForItsReads) {
  ScriptedRobot inner(Counting(20));
  FaultPlan plan;
  plan.stale_state_at = 0.05;
  plan.stale_state_reads = 3;
  FaultInjectingRobot robot(inner, plan);
  robot.Connect();
  Observation obs;
  std::vector<double> times;
  std::vector<bool> fresh;
  while (robot.Read(obs) == IoStatus::kOk) {
    times.push_back(obs.time);
    fresh.push_back(obs.tactile_fresh);
  }
  ASSERT_GE(times.size(), 9u);
  // reads 5, 6, 7 repeat read 4's state, then it recovers with read 8
  for (std::size_t i = 5; i <= 7; ++i) {
    EXPECT_DOUBLE_EQ(times[i], 0.04) << i;
    EXPECT_FALSE(fresh[i]) << i;
  }
  EXPECT_TRUE(fresh[4]);
  EXPECT_DOUBLE_EQ(times[8], 0.08);
  EXPECT_TRUE(fresh[8]);
}

TEST(FaultInjectingRobotTest, DroppedTactileFramesHoldTheLastFrame) {
  ScriptedRobot inner(Counting(20));
  FaultPlan plan;
  plan.drop_tactile_at = 0.10;
  FaultInjectingRobot robot(inner, plan);
  robot.Connect();
  Observation obs;
  while (robot.Read(obs) == IoStatus::kOk) {
    if (obs.time < 0.095) continue;
    EXPECT_FALSE(obs.tactile_fresh) << obs.time;
    EXPECT_EQ(obs.tactile.s[0], 1009) << obs.time;       // the frame of 0.09 s, held
    EXPECT_NEAR(obs.joint_positions[0], obs.time, 1e-12);  // the arm state keeps coming
  }
}

TEST(FaultInjectingRobotTest, AProtectiveStopIsReportedAndStopsTheArm) {
  ScriptedRobot inner(Counting(20));
  FaultPlan plan;
  plan.protective_stop_at = 0.03;
  FaultInjectingRobot robot(inner, plan);
  robot.Connect();
  Observation obs;
  Command servo = Command::Gripper(9, 9, 9);
  servo.arm_mode = ArmMode::kServoJoints;
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
    EXPECT_EQ(obs.protective_stop, i >= 3) << i;
    ASSERT_EQ(robot.Write(servo), IoStatus::kOk);
    EXPECT_EQ(inner.commands().back().arm_mode, i >= 3 ? ArmMode::kHold : ArmMode::kServoJoints) << i;
    EXPECT_TRUE(inner.commands().back().gripper_write);  // the gripper still takes requests
  }
}

TEST(FaultInjectingRobotTest, AGripperFaultIsReportedAndDropsGripperWrites) {
  ScriptedRobot inner(Counting(20));
  FaultPlan plan;
  plan.gripper_fault_at = 0.02;
  plan.gripper_fault = 0x08;
  FaultInjectingRobot robot(inner, plan);
  robot.Connect();
  Observation obs;
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
    EXPECT_EQ(obs.gripper.g_flt, i >= 2 ? 0x08 : 0x00) << i;
    ASSERT_EQ(robot.Write(Command::Gripper(255, 255, 255)), IoStatus::kOk);
    EXPECT_EQ(inner.commands().back().gripper_write, i < 2) << i;
  }
}

TEST(FaultInjectingRobotTest, ConnectRewindsThePlan) {
  ScriptedRobot inner(Counting(10));
  FaultPlan plan;
  plan.protective_stop_at = 0.0;
  FaultInjectingRobot robot(inner, plan);
  Observation obs;
  for (int run = 0; run < 2; ++run) {
    robot.Connect();
    ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
    EXPECT_TRUE(obs.protective_stop);
    EXPECT_DOUBLE_EQ(obs.time, 0.0);
  }
}

}  // namespace
}  // namespace slip

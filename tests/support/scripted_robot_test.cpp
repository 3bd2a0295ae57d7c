// The scripted fake robot: playback, recording, scripted failures, and the RobotInterface contract.

#include "tests/support/scripted_robot.h"

#include <gtest/gtest.h>

#include "tests/support/robot_contract.h"

namespace slip::testing_support {
namespace {

TEST(ScriptedRobotTest, PlaysTheScriptAndRecordsTheCommands) {
  ScriptedRobot robot(MakeScript(3, 100.0, [](int i, Observation& o) { o.joint_positions[0] = 0.1 * i; }));
  robot.Connect();
  Observation obs;
  ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  EXPECT_DOUBLE_EQ(obs.time, 0.0);
  EXPECT_TRUE(obs.tactile_fresh);
  ASSERT_EQ(robot.Write(Command::Gripper(10, 20, 30)), IoStatus::kOk);
  ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  EXPECT_DOUBLE_EQ(obs.time, 0.01);
  EXPECT_DOUBLE_EQ(obs.joint_positions[0], 0.1);
  ASSERT_EQ(robot.Write(Command::Hold()), IoStatus::kOk);
  EXPECT_EQ(robot.Read(obs), IoStatus::kFinished);  // the last observation ends the episode
  EXPECT_DOUBLE_EQ(obs.time, 0.02);
  ASSERT_EQ(robot.commands().size(), 2u);
  EXPECT_EQ(robot.commands()[0].gripper_position, 10);
  EXPECT_EQ(robot.reads(), 3);
  // Connect rewinds
  robot.Connect();
  EXPECT_TRUE(robot.commands().empty());
  ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  EXPECT_DOUBLE_EQ(obs.time, 0.0);
}

TEST(ScriptedRobotTest, FailsAtTheScriptedReadWithItsReason) {
  ScriptedRobot robot(MakeScript(10));
  robot.FailAtRead(2, "link lost");
  robot.Connect();
  Observation obs;
  EXPECT_EQ(robot.Read(obs), IoStatus::kOk);
  EXPECT_EQ(robot.Read(obs), IoStatus::kOk);
  EXPECT_EQ(robot.Read(obs), IoStatus::kFailed);
  EXPECT_STREQ(robot.failure_reason(), "link lost");
  EXPECT_DOUBLE_EQ(obs.time, 0.01);
}

TEST(ScriptedRobotTest, CallsTheReadHookWithTheReadNumber) {
  ScriptedRobot robot(MakeScript(4));
  std::vector<int> seen;
  seen.reserve(8);
  robot.OnRead([&](int i) { seen.push_back(i); });
  robot.Connect();
  Observation obs;
  while (robot.Read(obs) == IoStatus::kOk) {
  }
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3}));
}

INSTANTIATE_TEST_SUITE_P(
    ScriptedRobot, RobotContractTest,
    ::testing::Values(RobotContractCase{
        "ScriptedRobot", [] { return std::make_unique<ScriptedRobot>(MakeScript(60)); },
        [] {
          auto robot = std::make_unique<ScriptedRobot>(MakeScript(60));
          robot->FailAtRead(30, "scripted link failure");
          return robot;
        },
        100, 1e-12}),
    RobotContractName);

}  // namespace
}  // namespace slip::testing_support

#include "engine/core/safety_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace slip {
namespace {

RobotDescription Ur5() {
  RobotDescription d;
  for (int j = 0; j < kArmJoints; ++j) {
    d.joint_lower[j] = -2 * M_PI;
    d.joint_upper[j] = 2 * M_PI;
  }
  d.joint_lower[2] = -M_PI;
  d.joint_upper[2] = M_PI;
  return d;  // 100 Hz, pi rad/s: at most pi / 100 rad per tick
}

Observation At(const std::array<double, kArmJoints>& q, double tool_rotation = 0.0) {
  Observation o;
  o.joint_positions = q;
  o.tool_rotation = tool_rotation;
  return o;
}

Command Servo(const std::array<double, kArmJoints>& q) {
  Command c;
  c.arm_mode = ArmMode::kServoJoints;
  c.joint_targets = q;
  return c;
}

Command Turn(double angle) {
  Command c;
  c.arm_mode = ArmMode::kToolRotation;
  c.tool_rotation = angle;
  return c;
}

constexpr double kStep = M_PI / 100.0;  // [rad] one tick's travel

TEST(SafetyFilterTest, NonFiniteArmTargetBecomesHoldButKeepsTheGripper) {
  SafetyFilter f(Ur5());
  Command c = Command::Gripper(200, 10, 20);
  c.arm_mode = ArmMode::kServoJoints;
  c.joint_targets[3] = std::numeric_limits<double>::quiet_NaN();
  const Command out = f.Apply(c, Observation{});
  EXPECT_EQ(out.arm_mode, ArmMode::kHold);
  EXPECT_TRUE(out.gripper_write);
  EXPECT_EQ(out.gripper_position, 200);
  EXPECT_EQ(f.stats().rejected_non_finite, 1);
}

TEST(SafetyFilterTest, ANonFiniteMeasurementHoldsTheArm) {
  SafetyFilter f(Ur5());
  Observation o;
  o.joint_positions[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(f.Apply(Servo({}), o).arm_mode, ArmMode::kHold);
  EXPECT_EQ(f.Apply(Command::Hold(), o).arm_mode, ArmMode::kHold);  // nothing to move: no rejection
  EXPECT_EQ(f.stats().rejected_non_finite, 1);
}

TEST(SafetyFilterTest, ClampsJointsAndToolRotationIntoTheLimits) {
  SafetyFilter f(Ur5());
  // standing next to the limits, a target beyond them
  const Observation o = At({0.0, 0.0, M_PI - 0.001, 0.0, -2 * M_PI + 0.001, 0.0});
  const Command out = f.Apply(Servo({0.0, 0.0, 4.0, 0.0, -7.0, 0.0}), o);
  EXPECT_DOUBLE_EQ(out.joint_targets[2], M_PI);
  EXPECT_DOUBLE_EQ(out.joint_targets[4], -2 * M_PI);
  EXPECT_EQ(f.stats().clamped_joints, 2);
  SafetyFilter g(Ur5());
  EXPECT_DOUBLE_EQ(g.Apply(Turn(5.0), At({}, M_PI - 0.001)).tool_rotation, M_PI);
}

TEST(SafetyFilterTest, SmallStepsPassUnchanged) {
  SafetyFilter f(Ur5());
  EXPECT_DOUBLE_EQ(f.Apply(Turn(0.017), At({}, 0.0)).tool_rotation, 0.017);
  const Command out = f.Apply(Servo({0.01, -0.02, 0.03, 0.0, 0.0, 0.0}), At({}));
  EXPECT_DOUBLE_EQ(out.joint_targets[1], -0.02);
  EXPECT_EQ(f.stats().rejected_non_finite, 0);
  EXPECT_EQ(f.stats().rate_limited_joints, 0);
  EXPECT_EQ(f.stats().rate_limited_tool_rotations, 0);
}

TEST(SafetyFilterTest, AJointJumpIsSpreadAtTheSpeedLimitFromTheMeasurement) {
  SafetyFilter f(Ur5());
  EXPECT_NEAR(f.max_step(), kStep, 1e-15);
  const Observation o = At({0.5, 0.0, 0.0, 0.0, 0.0, 0.0});
  const Command first = f.Apply(Servo({1.5, -1.0, 0.0, 0.0, 0.0, 0.0}), o);
  EXPECT_NEAR(first.joint_targets[0], 0.5 + kStep, 1e-8);  // from where the arm is
  EXPECT_NEAR(first.joint_targets[1], -kStep, 1e-8);
  // a continuing stream steps from the previous target, whatever the (lagging) measurement says
  const Command second = f.Apply(Servo({1.5, -1.0, 0.0, 0.0, 0.0, 0.0}), o);
  EXPECT_NEAR(second.joint_targets[0], 0.5 + 2 * kStep, 1e-8);
  EXPECT_EQ(f.stats().rate_limited_joints, 2);
}

TEST(SafetyFilterTest, AGoalIsApproachedThroughHoldsUntilReached) {
  // a controller that commands a target once and then holds (the grasp procedure's slope) still
  // gets there, one tick's turn at a time
  SafetyFilter f(Ur5());
  const double goal = 10.0 * M_PI / 180.0;
  Command out = f.Apply(Turn(goal), At({}, 0.0));
  EXPECT_EQ(out.arm_mode, ArmMode::kToolRotation);
  EXPECT_NEAR(out.tool_rotation, kStep, 1e-8);
  int ticks = 1;
  while (ticks < 100) {
    out = f.Apply(Command::Hold(), At({}, 0.0));
    if (out.arm_mode == ArmMode::kHold) break;
    ++ticks;
    EXPECT_LE(out.tool_rotation, goal);
  }
  EXPECT_EQ(ticks, 6);  // ceil(10 deg / 1.8 deg)
  EXPECT_EQ(f.stats().rate_limited_tool_rotations, 5);
  // reached: later holds pass as holds
  EXPECT_EQ(f.Apply(Command::Hold(), At({}, goal)).arm_mode, ArmMode::kHold);
}

TEST(SafetyFilterTest, AModeChangeStartsFromTheMeasurement) {
  SafetyFilter f(Ur5());
  static_cast<void>(f.Apply(Servo({1.0, 0.0, 0.0, 0.0, 0.0, 0.0}), At({})));
  // the tool rotation starts where the tool is, not where an old rotation target was
  const Command turn = f.Apply(Turn(1.0), At({}, 0.3));
  EXPECT_NEAR(turn.tool_rotation, 0.3 + kStep, 1e-8);
  const Command servo = f.Apply(Servo({1.0, 0.0, 0.0, 0.0, 0.0, 0.0}), At({0.2, 0.0, 0.0, 0.0, 0.0, 0.0}));
  EXPECT_NEAR(servo.joint_targets[0], 0.2 + kStep, 1e-8);
}

TEST(SafetyFilterTest, ARejectedCommandDropsThePendingGoal) {
  SafetyFilter f(Ur5());
  static_cast<void>(f.Apply(Turn(1.0), At({})));
  static_cast<void>(f.Apply(Turn(std::numeric_limits<double>::quiet_NaN()), At({})));
  EXPECT_EQ(f.Apply(Command::Hold(), At({})).arm_mode, ArmMode::kHold);
}

}  // namespace
}  // namespace slip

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
  return d;
}

TEST(SafetyFilterTest, NonFiniteArmTargetBecomesHoldButKeepsTheGripper) {
  SafetyFilter f(Ur5());
  Command c = Command::Gripper(200, 10, 20);
  c.arm_mode = ArmMode::kServoJoints;
  c.joint_targets[3] = std::numeric_limits<double>::quiet_NaN();
  const Command out = f.Apply(c);
  EXPECT_EQ(out.arm_mode, ArmMode::kHold);
  EXPECT_TRUE(out.gripper_write);
  EXPECT_EQ(out.gripper_position, 200);
  EXPECT_EQ(f.stats().rejected_non_finite, 1);
}

TEST(SafetyFilterTest, ClampsJointsAndToolRotation) {
  SafetyFilter f(Ur5());
  Command c;
  c.arm_mode = ArmMode::kServoJoints;
  c.joint_targets = {0.0, 0.0, 4.0, 0.0, -7.0, 0.0};
  const Command out = f.Apply(c);
  EXPECT_DOUBLE_EQ(out.joint_targets[2], M_PI);
  EXPECT_DOUBLE_EQ(out.joint_targets[4], -2 * M_PI);
  EXPECT_EQ(f.stats().clamped_joints, 2);
  Command r;
  r.arm_mode = ArmMode::kToolRotation;
  r.tool_rotation = 5.0;
  EXPECT_DOUBLE_EQ(f.Apply(r).tool_rotation, M_PI);
}

TEST(SafetyFilterTest, FiniteCommandsPassUnchanged) {
  SafetyFilter f(Ur5());
  Command c;
  c.arm_mode = ArmMode::kToolRotation;
  c.tool_rotation = 0.17;
  EXPECT_DOUBLE_EQ(f.Apply(c).tool_rotation, 0.17);
  EXPECT_EQ(f.stats().rejected_non_finite, 0);
}

}  // namespace
}  // namespace slip

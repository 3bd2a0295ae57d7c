#include "engine/core/robot_description.h"

#include <gtest/gtest.h>

namespace slip {
namespace {

TEST(RobotDescriptionTest, JointLimitsAndTheSmallestGivenSpeed) {
  RobotDescription d;
  d.joint_speed_limit = 9.0;
  std::array<ArmJointLimits, kArmJoints> joints;
  for (int j = 0; j < kArmJoints; ++j) joints[j] = {-1.0 - j, 1.0 + j, 3.0 + j};
  joints[4].velocity = 0.0;  // none given: does not count
  joints[3].velocity = 2.5;
  SetArmJointLimits(d, joints);
  for (int j = 0; j < kArmJoints; ++j) {
    EXPECT_DOUBLE_EQ(d.joint_lower[j], -1.0 - j);
    EXPECT_DOUBLE_EQ(d.joint_upper[j], 1.0 + j);
  }
  EXPECT_DOUBLE_EQ(d.joint_speed_limit, 2.5);
}

TEST(RobotDescriptionTest, NoSpeedGivenKeepsTheDescriptionsSpeed) {
  RobotDescription d;
  d.joint_speed_limit = 1.25;
  std::array<ArmJointLimits, kArmJoints> joints{};
  SetArmJointLimits(d, joints);
  EXPECT_DOUBLE_EQ(d.joint_speed_limit, 1.25);
  EXPECT_DOUBLE_EQ(d.joint_upper[0], 0.0);
}

}  // namespace
}  // namespace slip

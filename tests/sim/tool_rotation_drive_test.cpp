#include "engine/sim/tool_rotation_drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/grasp_frame.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

SlipRigConfig TrainB() {
  SlipRigConfig c;
  c.object_urdf = ResolveObjectUrdf("train_b");
  return c;
}

Eigen::Isometry3d Tool(const SlipRig& rig) {
  const JointArray q = ArmJoints(rig);
  return rig.kinematics().Forward(Eigen::Map<const JointVector>(q.data()));
}

TEST(ToolRotationDriveTest, WithoutACommandTheArmHoldsItsStartJoints) {
  SlipRig rig(TrainB());
  rig.HoldObject(true);
  const JointArray q0 = ArmJoints(rig);
  ToolRotationDrive drive(rig);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(drive.Step(), StepStatus::kOk);
  EXPECT_EQ(ArmJoints(rig), q0);
  EXPECT_FALSE(drive.servo().active());
}

TEST(ToolRotationDriveTest, TurnsTheToolAboutThePadsMidpoint) {
  SlipRig rig(TrainB());
  rig.HoldObject(true);
  ToolRotationDrive drive(rig);
  const Eigen::Isometry3d& X_TG = rig.description().X_tool_grasp;
  const Eigen::Isometry3d start = rig.X_base_tool_start();
  drive.Command(10.0 * kDeg);
  // the servo's rotation advances by the slope rate per UR cycle (8 ms), no faster
  const double cycle_step = rig.description().tool_rotation_rate / rig.description().arm_control_rate_hz;
  double previous = 0.0;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(drive.Step(), StepStatus::kOk);
    EXPECT_LE(drive.servo().rotation() - previous, cycle_step * (1.0 + 1e-12)) << i;
    previous = drive.servo().rotation();
  }
  // the arm has followed: the tool turned by the target about the grasp axis
  EXPECT_NEAR(ToolRotationAboutGraspAxis(start.linear(), Tool(rig).linear(), X_TG), 10.0 * kDeg, 1e-6);
  EXPECT_NEAR(((Tool(rig) * X_TG).translation() - (start * X_TG).translation()).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(drive.servo().rotation(), 10.0 * kDeg);
}

TEST(ToolRotationDriveTest, JointTargetsTakeOverFromTheRotation) {
  SlipRig rig(TrainB());
  rig.HoldObject(true);
  ToolRotationDrive drive(rig);
  drive.Command(30.0 * kDeg);
  for (int i = 0; i < 50; ++i) drive.Step();
  JointArray hold = ArmJoints(rig);
  drive.CommandJointTargets(hold);
  EXPECT_FALSE(drive.servo().active());
  for (int i = 0; i < 400; ++i) drive.Step();
  const JointArray q = ArmJoints(rig);
  for (int j = 0; j < kArmJoints; ++j) EXPECT_NEAR(q[j], hold[j], 1e-9) << j;
}

}  // namespace
}  // namespace slip

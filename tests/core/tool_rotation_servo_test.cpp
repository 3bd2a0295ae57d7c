#include "engine/core/tool_rotation_servo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/core/grasp_frame.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Isometry3d StartTool() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  X.translation() = Eigen::Vector3d(0.45, 0.11, 0.35);
  return X;
}

RobotDescription Ur5() {
  RobotDescription d;
  for (int j = 0; j < kArmJoints; ++j) {
    d.joint_lower[j] = -2 * M_PI;
    d.joint_upper[j] = 2 * M_PI;
  }
  d.joint_lower[2] = -M_PI;
  d.joint_upper[2] = M_PI;
  // the pads' midpoint 0.15 m along the approach axis, grasp axis along tool -y
  d.X_tool_grasp.linear().col(0) = -Eigen::Vector3d::UnitY();
  d.X_tool_grasp.linear().col(2) = -Eigen::Vector3d::UnitX();
  d.X_tool_grasp.linear().col(1) = Eigen::Vector3d::UnitZ();
  d.X_tool_grasp.translation() = Eigen::Vector3d(0.0, 0.0, 0.15);
  return d;
}

class ToolRotationServoTest : public ::testing::Test {
 protected:
  void Start(const RobotDescription& d) {
    robot_ = d;
    servo_ = std::make_unique<ToolRotationServo>(d, kinematics_);
    JointVector ref;
    ref << 0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0;
    const JointVector q0 = *kinematics_.InverseNearest(StartTool(), ref);
    for (int j = 0; j < kArmJoints; ++j) q_[j] = q0(j);
    servo_->Reset(StartTool(), q_);
  }
  // one UR cycle with a perfect arm (it reaches each target)
  bool Cycle() {
    JointArray target{};
    if (!servo_->Update(q_, target)) return false;
    q_ = target;
    return true;
  }
  double ToolRotationNow() const {
    return ToolRotationAboutGraspAxis(StartTool().linear(), kinematics_.Forward(Eigen::Map<const JointVector>(q_.data())).linear(),
                                      robot_.X_tool_grasp);
  }

  UrKinematics kinematics_;
  RobotDescription robot_;
  std::unique_ptr<ToolRotationServo> servo_;
  JointArray q_{};
};

TEST_F(ToolRotationServoTest, InactiveUntilATargetIsSet) {
  Start(Ur5());
  EXPECT_FALSE(servo_->active());
  EXPECT_FALSE(Cycle());
  servo_->SetTarget(0.0);
  EXPECT_TRUE(servo_->active());
  const JointArray before = q_;
  EXPECT_TRUE(Cycle());
  for (int j = 0; j < kArmJoints; ++j) EXPECT_NEAR(q_[j], before[j], 1e-12);
  servo_->Deactivate();
  EXPECT_FALSE(Cycle());
}

TEST_F(ToolRotationServoTest, TurnsAtTheSlopeRateAboutThePadMidpoint) {
  Start(Ur5());
  const double target = 10.0 * kDeg, step = 1.0 / 125.0;  // 1 rad/s at 125 Hz
  servo_->SetTarget(target);
  const Eigen::Vector3d pads = (StartTool() * robot_.X_tool_grasp).translation();
  int cycles = 0;
  while (servo_->rotation() < target && cycles < 100) {
    const double before = servo_->rotation();
    ASSERT_TRUE(Cycle());
    ++cycles;
    EXPECT_NEAR(servo_->rotation() - before, std::min(step, target - before), 1e-15);
    EXPECT_NEAR(ToolRotationNow(), servo_->rotation(), 1e-9);
    const Eigen::Isometry3d X = kinematics_.Forward(Eigen::Map<const JointVector>(q_.data()));
    EXPECT_NEAR(((X * robot_.X_tool_grasp).translation() - pads).norm(), 0.0, 1e-9);
  }
  EXPECT_EQ(cycles, static_cast<int>(std::ceil(target / step)));
  EXPECT_DOUBLE_EQ(servo_->rotation(), target);
  // back the other way, from where it is
  servo_->SetTarget(0.0);
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(Cycle());
  EXPECT_NEAR(ToolRotationNow(), 0.0, 1e-9);
  EXPECT_EQ(servo_->speed_limited_cycles(), 0);
  EXPECT_EQ(servo_->unreachable_cycles(), 0);
}

TEST_F(ToolRotationServoTest, NoJointFasterThanTheSpeedLimit) {
  RobotDescription d = Ur5();
  d.tool_rotation_rate = 3.0;      // [rad/s] faster than the joints may follow
  d.joint_speed_limit = 0.5;       // [rad/s]
  Start(d);
  servo_->SetTarget(30.0 * kDeg);
  const double joint_step = d.joint_speed_limit / d.arm_control_rate_hz;
  for (int i = 0; i < 100; ++i) {
    const JointArray before = q_;
    ASSERT_TRUE(Cycle());
    for (int j = 0; j < kArmJoints; ++j) EXPECT_LE(std::abs(q_[j] - before[j]), joint_step * (1.0 + 1e-6)) << i;
  }
  EXPECT_GT(servo_->speed_limited_cycles(), 0);
  EXPECT_GT(servo_->rotation(), 0.0);
  EXPECT_NEAR(ToolRotationNow(), servo_->rotation(), 1e-9);
}

TEST_F(ToolRotationServoTest, HoldsWhereTheJointLimitsEnd) {
  Start(Ur5());
  // every joint may move only 3 degrees from where it starts
  for (int j = 0; j < kArmJoints; ++j) {
    robot_.joint_upper[j] = q_[j] + 3.0 * kDeg;
    robot_.joint_lower[j] = q_[j] - 3.0 * kDeg;
  }
  const JointArray q_start = q_;
  servo_ = std::make_unique<ToolRotationServo>(robot_, kinematics_);
  servo_->Reset(StartTool(), q_start);
  servo_->SetTarget(20.0 * kDeg);
  for (int i = 0; i < 60; ++i) ASSERT_TRUE(Cycle());
  EXPECT_GT(servo_->unreachable_cycles(), 0);
  for (int j = 0; j < kArmJoints; ++j) {
    EXPECT_GE(q_[j], robot_.joint_lower[j]);
    EXPECT_LE(q_[j], robot_.joint_upper[j]);
  }
  EXPECT_LT(servo_->rotation(), 20.0 * kDeg);
  EXPECT_NEAR(ToolRotationNow(), servo_->rotation(), 1e-9);
}

TEST(ToolRotationServoConfigTest, RejectsNonPositiveRates) {
  RobotDescription d;
  d.tool_rotation_rate = 0.0;
  EXPECT_THROW(ToolRotationServo(d, UrKinematics()), std::invalid_argument);
}

}  // namespace
}  // namespace slip

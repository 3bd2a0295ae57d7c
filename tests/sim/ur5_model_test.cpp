// The UR5 asset against the DH model: URDF kinematics, the Bullet multibody built from it, and
// the servo holding it up under gravity within its torque limits.

#include <gtest/gtest.h>

#include <random>

#include "engine/core/ur_kinematics.h"
#include "engine/sim/arm_servo.h"
#include "engine/sim/urdf_loader.h"
#include "engine/sim/world.h"
#include "slip_build_info.h"

namespace slip {
namespace {

const std::string kUr5 = std::string(SLIP_SOURCE_DIR) + "/assets/robots/ur5/ur5.urdf";

JointVector RandomQ(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  JointVector q;
  for (int i = 0; i < 6; ++i) q(i) = u(rng);
  return q;
}

void ExpectPoseNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol);
  EXPECT_LT((a.linear() - b.linear()).norm(), tol);
}

TEST(Ur5ModelTest, JointsAreRevoluteInRtdeOrderWithTheSpecMasses) {
  const auto m = LoadUrdf(kUr5);
  const std::vector<std::string> expected = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                             "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
  const auto movable = m->MovableJoints();
  ASSERT_EQ(movable.size(), 6u);
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(m->joints[movable[k]].name, expected[k]);
    EXPECT_EQ(m->joints[movable[k]].type, JointType::kRevolute);
    EXPECT_NEAR(m->joints[movable[k]].velocity_limit, M_PI, 1e-9);
    EXPECT_DOUBLE_EQ(m->joints[movable[k]].effort_limit, k < 3 ? 150.0 : 28.0);
  }
  // the UR5 link masses (assets/README.md): 3.7 + 8.393 + 2.275 + 1.219 + 1.219 + 0.1879 kg on the moving links
  EXPECT_NEAR(m->MovingMass(), 16.9939, 1e-9);
  EXPECT_NEAR(m->TotalMass(), 20.9939, 1e-9);
}

TEST(Ur5ModelTest, UrdfKinematicsEqualTheDhModel) {
  const auto m = LoadUrdf(kUr5);
  const UrKinematics kin;
  const int tool0 = m->FindLink("tool0");
  const auto movable = m->MovableJoints();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = RandomQ(rng);
    std::vector<double> q_all(m->joints.size(), 0.0);
    for (int k = 0; k < 6; ++k) q_all[movable[k]] = q(k);
    ExpectPoseNear(m->LinkPoseInRoot(tool0, q_all), kin.Forward(q), 1e-9);
  }
}

TEST(Ur5ModelTest, BulletMultibodyFramesEqualTheDhModel) {
  const auto m = LoadUrdf(kUr5);
  World world;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.3, -0.2, 0.8);
  X_WB.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const int id = world.AddModel(m, X_WB);
  const UrKinematics kin;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = RandomQ(rng);
    world.ResetJointState(id, std::vector<double>(q.data(), q.data() + 6));
    ExpectPoseNear(world.LinkPose(id, m->FindLink("tool0")), X_WB * kin.Forward(q), 1e-9);
    const auto back = world.JointPositions(id);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(back[k], q(k), 1e-12);
  }
}

TEST(Ur5ModelTest, ServoHoldsAndMovesTheArmAgainstGravityWithinTorqueLimits) {
  const auto m = LoadUrdf(kUr5);
  World world;
  const int id = world.AddModel(m, Eigen::Isometry3d::Identity());
  ArmServoConfig config;
  for (int k : m->MovableJoints()) {
    config.velocity_limits.push_back(m->joints[k].velocity_limit);
    config.effort_limits.push_back(m->joints[k].effort_limit);
  }
  ArmServo servo(config);
  const std::vector<double> q0 = {0.0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0.0};
  world.ResetJointState(id, q0);
  servo.Reset(q0);
  std::vector<double> target = q0;
  target[0] += 0.5;
  target[1] += 0.3;  // shoulder lifts the outstretched arm: the heaviest gravity load
  servo.CommandPosition(target);
  double max_error = 0.0;
  for (int i = 0; i < 2000; ++i) {
    servo.Advance(world.config().dt);
    for (size_t k = 0; k < 6; ++k) {
      JointServoCommand c;
      c.position = servo.reference_position()[k];
      c.velocity = servo.reference_velocity()[k];
      c.max_effort = config.effort_limits[k];
      world.SetJointServo(id, static_cast<int>(k), c);
    }
    ASSERT_EQ(world.Step(), StepStatus::kOk);
    const auto q = world.JointPositions(id);
    for (size_t k = 0; k < 6; ++k) {
      max_error = std::max(max_error, std::abs(q[k] - servo.reference_position()[k]));
    }
  }
  const auto q = world.JointPositions(id);
  for (size_t k = 0; k < 6; ++k) EXPECT_NEAR(q[k], target[k], 1e-4) << "joint " << k;
  EXPECT_LT(max_error, 1e-3);  // tracks the servo reference within 0.06 deg
}

TEST(Ur5ModelTest, TorqueLimitIsRespected) {
  // a 28 N m wrist cannot hold 150 N m: with the limit cut to 1 N m the shoulder sags
  const auto m = LoadUrdf(kUr5);
  World world;
  const int id = world.AddModel(m, Eigen::Isometry3d::Identity());
  const std::vector<double> q0 = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // arm stretched out horizontally
  world.ResetJointState(id, q0);
  for (int i = 0; i < 500; ++i) {
    for (int k = 0; k < 6; ++k) {
      JointServoCommand c;
      c.position = q0[k];
      c.max_effort = k == 1 ? 1.0 : 150.0;
      world.SetJointServo(id, k, c);
    }
    world.Step();
  }
  EXPECT_GT(std::abs(world.JointPositions(id)[1]), 0.5);
}

}  // namespace
}  // namespace slip

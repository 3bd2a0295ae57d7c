#include "engine/sim/sim_robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/config_error.h"
#include "engine/sim/urdf_loader.h"
#include "slip_build_info.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

SimRobotConfig TrainB() {
  SimRobotConfig c;
  c.rig.object_urdf = ResolveObjectUrdf("train_b");
  return c;
}

Command Turn(double angle) {
  Command c;
  c.arm_mode = ArmMode::kToolRotation;
  c.tool_rotation = angle;
  return c;
}

TEST(SimRobotTest, DescribeReadsTheArmsUrdfBeforeConnectAndAgreesAfter) {
  SimRobot robot(TrainB());
  const RobotDescription before = robot.Describe();
  // the arm's URDF is the one source of the limits
  UrdfLoadOptions frames_only;
  frames_only.load_meshes = false;
  frames_only.load_contact_sidecar = false;
  const auto arm = LoadUrdf(std::string(SLIP_SOURCE_DIR) + "/assets/robots/ur5/ur5.urdf", frames_only);
  const std::vector<int> movable = arm->MovableJoints();
  ASSERT_EQ(movable.size(), 6u);
  for (int j = 0; j < kArmJoints; ++j) {
    EXPECT_EQ(before.joint_lower[j], arm->joints[movable[j]].lower) << j;
    EXPECT_EQ(before.joint_upper[j], arm->joints[movable[j]].upper) << j;
    EXPECT_LE(before.joint_speed_limit, arm->joints[movable[j]].velocity_limit) << j;
  }
  EXPECT_DOUBLE_EQ(before.tick_rate_hz, 100.0);
  robot.Connect();
  const RobotDescription after = robot.Describe();
  EXPECT_EQ(after.joint_lower, before.joint_lower);
  EXPECT_EQ(after.joint_upper, before.joint_upper);
  EXPECT_EQ(after.joint_speed_limit, before.joint_speed_limit);
  EXPECT_EQ(after.joint_acceleration_limit, before.joint_acceleration_limit);
  EXPECT_EQ(after.tick_rate_hz, before.tick_rate_hz);
  EXPECT_EQ(after.arm_control_rate_hz, before.arm_control_rate_hz);
  EXPECT_EQ(after.tool_rotation_rate, before.tool_rotation_rate);
  EXPECT_TRUE(after.X_tool_grasp.isApprox(before.X_tool_grasp, 1e-12));
  EXPECT_TRUE(after.X_tool_grasp.isApprox(robot.rig().X_tool_pads(), 0.0));
  // the pads' midpoint lies on the approach axis, the grasp axis across it
  EXPECT_NEAR(after.X_tool_grasp.translation().head<2>().norm(), 0.0, 1e-9);
  EXPECT_GT(after.X_tool_grasp.translation().z(), 0.05);
  EXPECT_NEAR(after.X_tool_grasp.linear().col(0).z(), 0.0, 1e-9);
}

TEST(SimRobotTest, BaselineIsTheRoundedMeanOfTheFirstOpenFrames) {
  SimRobotConfig config = TrainB();
  config.baseline_frames = 3;
  // the same rig stepped by hand: its first three frames with the object held, nothing touching
  SlipRig rig(config.rig);
  rig.HoldObject(true);
  std::array<double, kFrameTaxels> sum{};
  int frames = 0;
  while (frames < 3) {
    rig.Step();
    if (!rig.tactile().FrameReady()) continue;
    for (int k = 0; k < kFrameTaxels; ++k) sum[k] += rig.tactile().frame().s[k];
    ++frames;
  }
  SimRobot robot(config);
  robot.Connect();
  Observation obs;
  ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  EXPECT_DOUBLE_EQ(obs.time, 0.0);
  for (int k = 0; k < kFrameTaxels; ++k) EXPECT_EQ(obs.tactile_baseline.s[k], std::lround(sum[k] / 3.0)) << k;
  EXPECT_EQ(obs.tactile_baseline.d[0], 0);
  EXPECT_EQ(obs.tactile_baseline.d[1], 0);
  EXPECT_NEAR(robot.rig().time(), rig.time(), 1e-12);  // Connect stopped at the third frame
}

TEST(SimRobotTest, ToolRotationCommandTurnsAtTheSlopeRateAndReportsTheTurn) {
  SimRobot robot(TrainB());
  robot.Connect();
  Observation obs;
  ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  EXPECT_DOUBLE_EQ(obs.tool_rotation, 0.0);
  // the servo's targets turn at the slope rate; the arm follows them a little behind (the UR servo's
  // acceleration limit), overshoots by a few hundredths of a degree and lands on the target
  const double rate = robot.Describe().tool_rotation_rate;
  double reached_9_deg = -1.0;
  for (int tick = 0; tick < 100; ++tick) {
    ASSERT_EQ(robot.Write(Turn(10.0 * kDeg)), IoStatus::kOk);
    ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
    if (reached_9_deg < 0.0 && obs.tool_rotation >= 9.0 * kDeg) reached_9_deg = obs.time;
    EXPECT_LE(obs.tool_rotation, 10.1 * kDeg) << tick;
  }
  EXPECT_GE(reached_9_deg, 9.0 * kDeg / rate);
  EXPECT_LT(reached_9_deg, 9.0 * kDeg / rate + 0.15);  // about 0.1 s behind: latch, servo ramp-up
  EXPECT_NEAR(obs.tool_rotation, 10.0 * kDeg, 1e-6);
}

TEST(SimRobotTest, JointTargetsStopTheToolRotation) {
  SimRobot robot(TrainB());
  robot.Connect();
  Observation obs;
  ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  for (int tick = 0; tick < 5; ++tick) {
    ASSERT_EQ(robot.Write(Turn(30.0 * kDeg)), IoStatus::kOk);
    ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  }
  Command hold;
  hold.arm_mode = ArmMode::kServoJoints;
  hold.joint_targets = obs.joint_positions;
  ASSERT_EQ(robot.Write(hold), IoStatus::kOk);
  for (int tick = 0; tick < 50; ++tick) ASSERT_EQ(robot.Read(obs), IoStatus::kOk);
  for (int j = 0; j < kArmJoints; ++j) EXPECT_NEAR(obs.joint_positions[j], hold.joint_targets[j], 1e-9) << j;
  EXPECT_LT(obs.tool_rotation, 10.0 * kDeg);
}

TEST(SimRobotTest, NeedsABaselineFrame) {
  SimRobotConfig config = TrainB();
  config.baseline_frames = 0;
  EXPECT_THROW(SimRobot robot(config), ConfigError);
}

}  // namespace
}  // namespace slip

#include "tools/slipsim/sim_cell.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>

#include "engine/scenario/experiment_scene.h"
#include "engine/scenario/scene_config.h"
#include "slip_build_info.h"

namespace slip::cli {
namespace {

SimRobotConfig TrainB() {
  ExperimentConfig c = ExperimentConfigFromScene(LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/stop/stop_train_b.yaml"));
  c.robot.duration = 0.2;
  return c.robot;
}

TEST(SimCellTest, TheStatePackageIsTheSimulatedArmAtTickZero) {
  SimCell cell(TrainB());
  cell.Connect();
  const hw::UrArmState s = cell.ArmState(static_cast<std::int32_t>(hw::UrProgramState::kRunning));
  EXPECT_EQ(s.timestamp, 0.0);
  EXPECT_EQ(s.program_state, 1);
  EXPECT_EQ(s.runtime_state, 2u);
  EXPECT_EQ(s.safety_mode, static_cast<std::int32_t>(hw::UrSafetyMode::kNormal));
  // actual_TCP_pose is tool0 in the base: the rotation vector gives back the kinematics' orientation
  const Eigen::Vector3d r(s.actual_tcp_pose[3], s.actual_tcp_pose[4], s.actual_tcp_pose[5]);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  const Eigen::Isometry3d X = cell.robot().rig().kinematics().Forward(Eigen::Map<const JointVector>(s.actual_q.data()));
  EXPECT_LT((R - X.linear()).norm(), 1e-9);
  EXPECT_NEAR(s.actual_tcp_pose[2], X.translation().z(), 1e-12);
  EXPECT_TRUE(cell.tactile_fresh());
}

TEST(SimCellTest, EachTickAdvancesToTheNextUrCycleAndCountsTheRequests) {
  SimCell cell(TrainB());
  cell.Connect();
  const std::array<double, 6> q = cell.ArmState(1).actual_q;
  hw::RobotiqGripperRequest close;
  close.r_pr = 255;
  close.r_sp = 255;
  close.r_fr = 255;
  ASSERT_TRUE(cell.Tick(hw::UrMotion::kServoJ, q, true, close));
  // the episode need not start on a UR cycle: the first one comes within 8 ms, then one every 8 ms
  const double first = cell.time();
  EXPECT_GT(first, 0.0);
  EXPECT_LE(first, 0.008 + 1e-12);
  EXPECT_TRUE(cell.robot().rig().ArmCycleDue()) << "a cycle ends where the arm's servo takes its next target";
  ASSERT_TRUE(cell.Tick(hw::UrMotion::kHold, q, false, close));
  EXPECT_NEAR(cell.time() - first, 0.008, 1e-12);
  const SimCellSummary s = cell.Summary();
  EXPECT_EQ(s.ticks, 2);
  EXPECT_EQ(s.motion_requests, 1u);
  EXPECT_EQ(s.gripper_requests, 1u);
  EXPECT_TRUE(s.gripper_closed);
  EXPECT_FALSE(s.arm_stopped);
  EXPECT_EQ(cell.gripper_status().g_pr, 255);
}

TEST(SimCellTest, AStopKeepsTheArmStoppedAndTheEndIsReported) {
  SimCell cell(TrainB());
  cell.Connect();
  std::array<double, 6> q = cell.ArmState(1).actual_q;
  const hw::RobotiqGripperRequest none;
  ASSERT_TRUE(cell.Tick(hw::UrMotion::kStop, q, false, none));
  q[5] += 0.1;
  int ticks = 1;
  while (cell.Tick(hw::UrMotion::kServoJ, q, false, none)) ++ticks;
  const SimCellSummary s = cell.Summary();
  EXPECT_TRUE(s.arm_stopped);
  EXPECT_EQ(s.stop_requests, 1u);
  EXPECT_EQ(s.motion_requests, 0u) << "servoj after the stop is not executed";
  EXPECT_NEAR(cell.ArmState(0).actual_q[5], q[5] - 0.1, 1e-3);
  EXPECT_FALSE(s.failed);
  EXPECT_NEAR(s.duration, 0.2, 1e-9);
  EXPECT_EQ(ticks + 1, s.ticks);
  EXPECT_GE(s.ticks, 25) << "0.2 s of 8 ms cycles (the last one cut at the episode's end)";
  EXPECT_LE(s.ticks, 26);
  const std::string json = SimCellSummaryJson(s);
  EXPECT_NE(json.find("\"arm_stopped\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"final_angle_deg\""), std::string::npos) << json;
}

}  // namespace
}  // namespace slip::cli

// SimRobot against the RobotInterface contract (alone and behind the fault injector), and the control
// loop's safety behaviour on the simulated robot: a joint jump is rate limited; a stale state or
// dropped tactile frames stop the episode within k ticks; a protective stop or a gripper fault within
// one tick.

#include "engine/sim/sim_robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "engine/core/control_loop.h"
#include "engine/core/fault_injecting_robot.h"
#include "tests/support/robot_contract.h"

namespace slip {
namespace {

using testing_support::RobotContractCase;
using testing_support::RobotContractName;
using testing_support::RobotContractTest;

SimRobotConfig TrainB(double seconds) {
  SimRobotConfig c;
  c.rig.object_urdf = ResolveObjectUrdf("train_b");
  c.duration = seconds;
  return c;
}

// blows up as soon as something moves (the fingers closing): any motion counts as a runaway
SimRobotConfig Failing() {
  SimRobotConfig c = TrainB(1.0);
  c.rig.world.max_linear_speed = 1e-12;
  c.rig.world.max_angular_speed = 1e-12;
  return c;
}

INSTANTIATE_TEST_SUITE_P(
    SimRobot, RobotContractTest,
    ::testing::Values(
        RobotContractCase{"SimRobot", [] { return std::make_unique<SimRobot>(TrainB(0.5)); },
                          [] { return std::make_unique<SimRobot>(Failing()); }, 100, 1e-9},
        RobotContractCase{"FaultInjectingSimRobot",
                          [] { return std::make_unique<FaultInjectingRobot>(std::make_unique<SimRobot>(TrainB(0.5)), FaultPlan{}); },
                          [] { return std::make_unique<FaultInjectingRobot>(std::make_unique<SimRobot>(Failing()), FaultPlan{}); },
                          100, 1e-9}),
    RobotContractName);

// closes the gripper once, then commands `jump` [rad] on the base joint from where it started
class GraspAndJump : public Controller {
 public:
  explicit GraspAndJump(double jump) : jump_(jump) {}
  ControllerInfo Info() const override { return {"grasp_and_jump", 100.0, false}; }
  void Reset(const RobotDescription&, const Observation& first) override {
    start_ = first.joint_positions;
    steps = 0;
  }
  Command Step(const Observation&) noexcept override {
    Command c = steps++ == 0 ? Command::Gripper(255, 255, 255) : Command::Hold();
    if (jump_ != 0.0) {
      c.arm_mode = ArmMode::kServoJoints;
      c.joint_targets = start_;
      c.joint_targets[0] += jump_;
    }
    return c;
  }
  int steps = 0;

 private:
  double jump_;
  std::array<double, kArmJoints> start_{};
};

struct Outcome {
  IoStatus status = IoStatus::kOk;
  std::string reason;
  int ticks = 0;
  double time = 0.0;  // [s] of the last observation
};

Outcome RunLoop(RobotInterface& robot, Controller& controller, const ControlLoopConfig& config = {}) {
  robot.Connect();
  ControlLoop loop(robot, config);
  Outcome out;
  out.status = loop.Start(controller);
  while (out.status == IoStatus::kOk) {
    out.status = loop.Tick();
    ++out.ticks;
  }
  out.reason = loop.failure_reason();
  out.time = loop.observation().time;
  return out;
}

TEST(SimRobotSafetyTest, ACommandedJointJumpIsRateLimited) {
  SimRobot robot(TrainB(0.6));
  robot.Connect();
  GraspAndJump controller(0.5);  // 0.5 rad at once: 16 ticks at 180 deg/s
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  const double step = M_PI / 100.0;  // [rad] 180 deg/s at 100 Hz
  const double start = loop.observation().joint_positions[0];
  double sent = start, fastest_command = 0.0;
  while (loop.Tick() == IoStatus::kOk) {
    const double target = loop.last_command().joint_targets[0];
    fastest_command = std::max(fastest_command, std::abs(target - sent));
    sent = target;
  }
  EXPECT_EQ(loop.status(), IoStatus::kFinished) << loop.failure_reason();
  EXPECT_LE(fastest_command, step + 1e-6);  // what reached the robot never jumped
  EXPECT_NEAR(sent - start, 0.5, 1e-9);     // but it got there
  EXPECT_NEAR(loop.observation().joint_positions[0] - start, 0.5, 1e-3);
  EXPECT_EQ(loop.safety().rate_limited_joints, 15);     // ceil(0.5 / (pi / 100)) - 1 ticks shortened
}

TEST(SimRobotSafetyTest, AStaleStateStopsTheEpisodeWithinKTicks) {
  SimRobot sim(TrainB(2.0));
  FaultPlan plan;
  plan.stale_state_at = 0.30;
  FaultInjectingRobot robot(sim, plan);
  GraspAndJump controller(0.0);
  ControlLoopConfig config;
  config.stale_ticks = 3;
  const Outcome out = RunLoop(robot, controller, config);
  EXPECT_EQ(out.status, IoStatus::kFailed);
  EXPECT_NE(out.reason.find("stale robot state"), std::string::npos) << out.reason;
  EXPECT_NEAR(sim.time(), 0.32, 1e-9);  // the third read at or after 0.30 s
  EXPECT_NEAR(out.time, 0.29, 1e-9);    // the last state the loop saw
}

TEST(SimRobotSafetyTest, DroppedTactileFramesStopTheEpisodeWithinKTicks) {
  SimRobot sim(TrainB(2.0));
  FaultPlan plan;
  plan.drop_tactile_at = 0.50;
  FaultInjectingRobot robot(sim, plan);
  GraspAndJump controller(0.0);
  const Outcome out = RunLoop(robot, controller);  // the default k = 3
  EXPECT_EQ(out.status, IoStatus::kFailed);
  EXPECT_NE(out.reason.find("stale tactile"), std::string::npos) << out.reason;
  EXPECT_NEAR(out.time, 0.52, 1e-9);
}

TEST(SimRobotSafetyTest, AProtectiveStopEndsTheEpisodeWithinOneTick) {
  SimRobot sim(TrainB(2.0));
  FaultPlan plan;
  plan.protective_stop_at = 0.405;
  FaultInjectingRobot robot(sim, plan);
  GraspAndJump controller(0.0);
  const Outcome out = RunLoop(robot, controller);
  EXPECT_EQ(out.status, IoStatus::kFailed);
  EXPECT_NE(out.reason.find("protective stop"), std::string::npos) << out.reason;
  EXPECT_NEAR(out.time, 0.41, 1e-9);  // the first tick after it
  EXPECT_EQ(controller.steps, 41);    // stepped with 0.00 .. 0.40 s, never with the stop
}

TEST(SimRobotSafetyTest, AGripperFaultEndsTheEpisodeWithinOneTick) {
  SimRobot sim(TrainB(2.0));
  FaultPlan plan;
  plan.gripper_fault_at = 0.2;
  FaultInjectingRobot robot(sim, plan);
  GraspAndJump controller(0.0);
  const Outcome out = RunLoop(robot, controller);
  EXPECT_EQ(out.status, IoStatus::kFailed);
  EXPECT_NE(out.reason.find("gFLT = 0x0E"), std::string::npos) << out.reason;
  EXPECT_NEAR(out.time, 0.2, 1e-9);
  EXPECT_EQ(controller.steps, 20);
}

TEST(SimRobotSafetyTest, WithoutFaultsTheEpisodeRunsToItsEnd) {
  SimRobot robot(TrainB(1.0));
  GraspAndJump controller(0.0);
  const Outcome out = RunLoop(robot, controller);
  EXPECT_EQ(out.status, IoStatus::kFinished) << out.reason;
  EXPECT_EQ(out.ticks, 100);
  EXPECT_EQ(out.reason, "");
}

}  // namespace
}  // namespace slip

// The loop's order (read -> step -> filter -> write), its rate check and its latency statistics,
// against a scripted robot.

#include "engine/core/control_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/config_error.h"

namespace slip {
namespace {

class ScriptedRobot : public RobotInterface {
 public:
  explicit ScriptedRobot(int ticks) : ticks_(ticks) {}
  RobotDescription Describe() const override {
    RobotDescription d;
    d.tick_rate_hz = 100.0;
    for (int j = 0; j < kArmJoints; ++j) {
      d.joint_lower[j] = -1.0;
      d.joint_upper[j] = 1.0;
    }
    return d;
  }
  void Connect() override {}
  void Disconnect() noexcept override {}
  IoStatus Read(Observation& obs) noexcept override {
    obs.time = 0.01 * reads_;
    log.push_back('r');
    return ++reads_ > ticks_ ? IoStatus::kFinished : IoStatus::kOk;
  }
  IoStatus Write(const Command& cmd) noexcept override {
    log.push_back('w');
    written.push_back(cmd);
    return IoStatus::kOk;
  }
  const char* failure_reason() const noexcept override { return ""; }
  bool real_time() const noexcept override { return false; }
  std::string log;
  std::vector<Command> written;

 private:
  int ticks_;
  int reads_ = 0;
};

class EchoTime : public Controller {
 public:
  explicit EchoTime(double rate = 100.0) : rate_(rate) {}
  ControllerInfo Info() const override { return {"echo", rate_, false}; }
  void Reset(const RobotDescription&, const Observation& first) override { reset_time = first.time; }
  Command Step(const Observation& obs) noexcept override {
    Command c;
    c.arm_mode = ArmMode::kServoJoints;
    c.joint_targets[0] = obs.time * 100.0;  // [rad] past the +-1 rad limits from the third tick: clamped
    c.joint_targets[1] = steps++ == 2 ? std::numeric_limits<double>::infinity() : 0.0;
    return c;
  }
  double reset_time = -1.0;
  int steps = 0;

 private:
  double rate_;
};

TEST(ControlLoopTest, ReadStepFilterWriteInOrder) {
  ScriptedRobot robot(4);
  EchoTime controller;
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  EXPECT_DOUBLE_EQ(controller.reset_time, 0.0);
  while (loop.Tick() == IoStatus::kOk) {
  }
  EXPECT_EQ(robot.log, "rwrwrwrwr");
  EXPECT_EQ(loop.ticks(), 4);
  // tick 2 had an infinite target: held; the others pass, clamped into +-1 rad
  EXPECT_EQ(robot.written[2].arm_mode, ArmMode::kHold);
  EXPECT_EQ(loop.safety().rejected_non_finite, 1);
  EXPECT_DOUBLE_EQ(robot.written[3].joint_targets[0], 1.0);
  const LatencySummary l = loop.StepLatency();
  EXPECT_EQ(l.samples, 4);
  EXPECT_LE(l.p50, l.p99);
  EXPECT_LE(l.p99, l.max);
}

TEST(ControlLoopTest, ControllerRateMustMatchTheRobotTick) {
  ScriptedRobot robot(4);
  EchoTime controller(125.0);
  ControlLoop loop(robot);
  EXPECT_THROW(static_cast<void>(loop.Start(controller)), ConfigError);
}

TEST(ControlLoopTest, SwapResetsTheNewControllerWithTheLatestObservation) {
  ScriptedRobot robot(10);
  EchoTime first, second;
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(first), IoStatus::kOk);
  ASSERT_EQ(loop.Tick(), IoStatus::kOk);
  ASSERT_EQ(loop.Tick(), IoStatus::kOk);
  loop.SwapController(second);
  EXPECT_DOUBLE_EQ(second.reset_time, 0.02);
  ASSERT_EQ(loop.Tick(), IoStatus::kOk);
  EXPECT_EQ(second.steps, 1);
  EXPECT_EQ(first.steps, 2);
}

}  // namespace
}  // namespace slip

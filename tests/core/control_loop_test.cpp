// The loop's order (read -> step -> filter -> write), its rate check, latency statistics and its
// safety behaviour (rate limit, stale robot, protective stop, gripper fault, deadlines), against the
// scripted fake robot.

#include "engine/core/control_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "engine/core/config_error.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/scripted_robot.h"

namespace slip {
namespace {

using testing_support::MakeScript;
using testing_support::ScriptedRobot;

// commands joint 0 to `target`, joint 1 to infinity at step `bad_step`; counts its steps
class JointCommander : public Controller {
 public:
  explicit JointCommander(double target = 0.0, double rate = 100.0, int bad_step = -1)
      : target_(target), rate_(rate), bad_step_(bad_step) {}
  ControllerInfo Info() const override { return {"joint_commander", rate_, false}; }
  void Reset(const RobotDescription&, const Observation& first) override {
    reset_time = first.time;
    steps = 0;
  }
  Command Step(const Observation& obs) noexcept override {
    last_time = obs.time;
    Command c;
    c.arm_mode = ArmMode::kServoJoints;
    c.joint_targets[0] = target_;
    c.joint_targets[1] = steps++ == bad_step_ ? std::numeric_limits<double>::infinity() : 0.0;
    return c;
  }
  double reset_time = -1.0, last_time = -1.0;
  int steps = 0;

 private:
  double target_, rate_;
  int bad_step_;
};

bool IsSafeCommand(const Command& c) { return c.arm_mode == ArmMode::kHold && !c.gripper_write; }

TEST(ControlLoopTest, ReadStepFilterWriteInOrder) {
  ScriptedRobot robot(MakeScript(5));
  robot.Connect();
  JointCommander controller(0.0, 100.0, 2);
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  EXPECT_DOUBLE_EQ(controller.reset_time, 0.0);
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(status, IoStatus::kFinished);
  EXPECT_EQ(loop.status(), IoStatus::kFinished);
  EXPECT_STREQ(loop.failure_reason(), "");
  EXPECT_EQ(robot.reads(), 5);
  ASSERT_EQ(robot.commands().size(), 4u);  // one write between two reads
  EXPECT_EQ(loop.ticks(), 4);
  EXPECT_DOUBLE_EQ(controller.last_time, 0.03);  // stepped with the observation read before
  // step 2 had an infinite target: held
  EXPECT_EQ(robot.commands()[2].arm_mode, ArmMode::kHold);
  EXPECT_EQ(robot.commands()[3].arm_mode, ArmMode::kServoJoints);
  EXPECT_EQ(loop.safety().rejected_non_finite, 1);
  const LatencySummary l = loop.StepLatency();
  EXPECT_EQ(l.samples, 4);
  EXPECT_LE(l.p50, l.p99);
  EXPECT_LE(l.p99, l.max);
  // finished is sticky: no more reads or writes
  EXPECT_EQ(loop.Tick(), IoStatus::kFinished);
  EXPECT_EQ(robot.commands().size(), 4u);
}

TEST(ControlLoopTest, ControllerRateMustMatchTheRobotTick) {
  ScriptedRobot robot(MakeScript(5));
  robot.Connect();
  JointCommander controller(0.0, 125.0);
  ControlLoop loop(robot);
  EXPECT_THROW(static_cast<void>(loop.Start(controller)), ConfigError);
}

TEST(ControlLoopTest, StaleTicksMustBePositive) {
  ScriptedRobot robot(MakeScript(5));
  ControlLoopConfig config;
  config.stale_ticks = 0;
  EXPECT_THROW({ ControlLoop loop(robot, config); }, ConfigError);
}

TEST(ControlLoopTest, SwapResetsTheNewControllerWithTheLatestObservation) {
  ScriptedRobot robot(MakeScript(10));
  robot.Connect();
  JointCommander first, second;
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

TEST(ControlLoopTest, ACommandedJointJumpIsRateLimited) {
  // the arm stands at 0; the controller asks for 1 rad at once, every tick
  ScriptedRobot robot(MakeScript(50));
  robot.Connect();
  JointCommander controller(1.0);
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  for (int i = 0; i < 40; ++i) ASSERT_EQ(loop.Tick(), IoStatus::kOk);
  const double step = M_PI / 100.0;  // 180 deg/s at 100 Hz
  const std::vector<Command>& sent = robot.commands();
  for (std::size_t i = 0; i < sent.size(); ++i)
    EXPECT_NEAR(sent[i].joint_targets[0], std::min(1.0, step * static_cast<double>(i + 1)), 1e-6) << "tick " << i;
  EXPECT_DOUBLE_EQ(sent.back().joint_targets[0], 1.0);  // reached after ceil(1 / step) = 32 ticks
  EXPECT_EQ(loop.safety().rate_limited_joints, 31);
}

TEST(ControlLoopTest, AStaleRobotStateEndsTheEpisodeWithinKTicks) {
  // time stops advancing after 0.10 s (read 10): reads 11, 12, 13 repeat it
  auto frozen = [](int i, Observation& o) {
    if (i > 10) o.time = 0.10;
  };
  ScriptedRobot robot(MakeScript(40, 100.0, frozen));
  robot.Connect();
  JointCommander controller;
  ControlLoopConfig config;
  config.stale_ticks = 3;
  ControlLoop loop(robot, config);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  int ticks = 0;
  while ((status = loop.Tick()) == IoStatus::kOk) ++ticks;
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_EQ(robot.reads(), 14);  // the third read without a new state
  EXPECT_EQ(ticks, 12);
  EXPECT_NE(std::strstr(loop.failure_reason(), "stale robot state"), nullptr) << loop.failure_reason();
  EXPECT_NE(std::strstr(loop.failure_reason(), "0.100 s"), nullptr) << loop.failure_reason();
  EXPECT_TRUE(IsSafeCommand(robot.commands().back()));
  EXPECT_TRUE(IsSafeCommand(loop.last_command()));
  // failed is sticky
  EXPECT_EQ(loop.Tick(), IoStatus::kFailed);
  EXPECT_EQ(robot.reads(), 14);
}

TEST(ControlLoopTest, FewerThanKStaleTicksPass) {
  // two repeated states, then the clock moves on: a hiccup, not a failure
  auto hiccup = [](int i, Observation& o) {
    if (i == 11 || i == 12) o.time = 0.10;
  };
  ScriptedRobot robot(MakeScript(30, 100.0, hiccup));
  robot.Connect();
  JointCommander controller;
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(status, IoStatus::kFinished) << loop.failure_reason();
}

TEST(ControlLoopTest, StaleTactileDataEndsTheEpisodeWithinKTicks) {
  auto no_frames = [](int i, Observation& o) { o.tactile_fresh = i < 20; };
  ScriptedRobot robot(MakeScript(40, 100.0, no_frames));
  robot.Connect();
  JointCommander controller;
  ControlLoopConfig config;
  config.stale_ticks = 4;
  ControlLoop loop(robot, config);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_EQ(robot.reads(), 24);  // reads 20..23 brought no frame
  EXPECT_NE(std::strstr(loop.failure_reason(), "stale tactile"), nullptr) << loop.failure_reason();
  EXPECT_TRUE(IsSafeCommand(robot.commands().back()));
}

TEST(ControlLoopTest, TheTactileLimitCountsFramePeriods) {
  // frames at 50 Hz, ticks at 100 Hz: every second read has a frame, k = 3 frame periods = 6 reads
  testing_support::ScriptedRobot robot(MakeScript(40, 100.0, [](int i, Observation& o) { o.tactile_fresh = i % 2 == 0; }),
                                       [] {
                                         RobotDescription d = testing_support::ScriptedRobotDescription();
                                         d.tactile_rate_hz = 50.0;
                                         return d;
                                       }());
  robot.Connect();
  JointCommander controller;
  ControlLoop loop(robot);
  EXPECT_EQ(loop.tactile_stale_limit(), 6);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(status, IoStatus::kFinished) << loop.failure_reason();
}

TEST(ControlLoopTest, AProtectiveStopEndsTheEpisodeInTheTickThatReadsIt) {
  ScriptedRobot robot(MakeScript(40, 100.0, [](int i, Observation& o) { o.protective_stop = i >= 15; }));
  robot.Connect();
  JointCommander controller;
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_EQ(robot.reads(), 16);                     // read 15 was the first with the stop
  EXPECT_EQ(controller.steps, 15);                  // the controller never saw it
  EXPECT_DOUBLE_EQ(controller.last_time, 0.14);
  EXPECT_NE(std::strstr(loop.failure_reason(), "protective stop"), nullptr) << loop.failure_reason();
  EXPECT_NE(std::strstr(loop.failure_reason(), "0.150 s"), nullptr) << loop.failure_reason();
  EXPECT_TRUE(IsSafeCommand(robot.commands().back()));
}

TEST(ControlLoopTest, AGripperFaultEndsTheEpisodeInTheTickThatReadsIt) {
  ScriptedRobot robot(MakeScript(40, 100.0, [](int i, Observation& o) {
    if (i >= 7) o.gripper.g_flt = 0x0E;
  }));
  robot.Connect();
  JointCommander controller;
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_EQ(robot.reads(), 8);
  EXPECT_EQ(controller.steps, 7);
  EXPECT_NE(std::strstr(loop.failure_reason(), "gFLT = 0x0E"), nullptr) << loop.failure_reason();
}

TEST(ControlLoopTest, AFaultInTheFirstObservationFailsTheStart) {
  ScriptedRobot robot(MakeScript(10, 100.0, [](int, Observation& o) { o.protective_stop = true; }));
  robot.Connect();
  JointCommander controller;
  ControlLoop loop(robot);
  EXPECT_EQ(loop.Start(controller), IoStatus::kFailed);
  EXPECT_EQ(controller.reset_time, -1.0);  // never reset: never stepped
  EXPECT_EQ(loop.Tick(), IoStatus::kFailed);
  EXPECT_EQ(controller.steps, 0);
}

TEST(ControlLoopTest, TheRobotsFailureReasonIsTheEpisodes) {
  ScriptedRobot robot(MakeScript(10));
  robot.FailAtRead(4, "rtde: connection reset");
  robot.Connect();
  JointCommander controller;
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_STREQ(loop.failure_reason(), "rtde: connection reset");
  // the link is gone: nothing more is written
  EXPECT_EQ(robot.commands().size(), 4u);
}

// a clock the test moves by hand [s]
double fake_now = 0.0;
double FakeClock() noexcept { return fake_now; }

// takes `slow` seconds of the fake clock at step `slow_step`
class SlowStep : public JointCommander {
 public:
  SlowStep(int slow_step, double slow) : slow_step_(slow_step), slow_(slow) {}
  Command Step(const Observation& obs) noexcept override {
    if (steps == slow_step_) fake_now += slow_;
    return JointCommander::Step(obs);
  }

 private:
  int slow_step_;
  double slow_;
};

TEST(ControlLoopTest, MissedDeadlinesAreCounted) {
  for (bool real_time : {false, true}) {
    fake_now = 0.0;
    ScriptedRobot robot(MakeScript(20));
    robot.SetRealTime(real_time);
    // a real-time robot's Read returns a period after the previous one; read 8 comes 1.5 periods late
    robot.OnRead([](int i) { fake_now += i == 8 ? 0.025 : 0.010; });
    robot.Connect();
    SlowStep controller(3, 0.012);  // step 3 takes 12 ms of the 10 ms tick
    ControlLoopConfig config;
    config.clock = FakeClock;
    ControlLoop loop(robot, config);
    ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
    IoStatus status = IoStatus::kOk;
    while ((status = loop.Tick()) == IoStatus::kOk) {
    }
    ASSERT_EQ(status, IoStatus::kFinished);
    const DeadlineStats& d = loop.deadlines();
    EXPECT_EQ(d.step_overruns, 1);
    EXPECT_EQ(d.tick_overruns, 1);
    // on a real-time robot: read 8 (late), and read 4 after the slow step 3 (12 ms + 10 ms)
    EXPECT_EQ(d.late_reads, real_time ? 2 : 0);
    EXPECT_EQ(d.total(), real_time ? 4 : 2);
    EXPECT_NEAR(loop.StepLatency().max, 0.012, 1e-12);
  }
}

TEST(ControlLoopTest, TicksDoNotAllocate) {
  // the fault path included: a protective stop ends it
  ScriptedRobot robot(MakeScript(60, 100.0, [](int i, Observation& o) { o.protective_stop = i >= 50; }));
  robot.Connect();
  JointCommander controller(1.0);
  ControlLoop loop(robot);
  ASSERT_EQ(loop.Start(controller), IoStatus::kOk);
  const long before = testing_support::Allocations();
  IoStatus status = IoStatus::kOk;
  while ((status = loop.Tick()) == IoStatus::kOk) {
  }
  EXPECT_EQ(testing_support::Allocations() - before, 0);
  EXPECT_EQ(status, IoStatus::kFailed);
}

}  // namespace
}  // namespace slip

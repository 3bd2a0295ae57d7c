#include "engine/hardware/robot/hardware_robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "engine/core/control_loop.h"
#include "tests/hardware/robot/fake_links.h"
#include "tests/hardware/robot/test_description.h"
#include "tests/support/robot_contract.h"

namespace slip::hw {
namespace {

using testing_support::FakeArmLink;
using testing_support::FakeArmScript;
using testing_support::FakeGripperLink;
using testing_support::FakeTactileLink;
using testing_support::HardwareTestDescription;
using testing_support::RobotContractCase;
using testing_support::RobotContractName;
using testing_support::RobotContractTest;

HardwareRobotConfig TestConfig(bool allow_motion = true) {
  HardwareRobotConfig c;
  c.description = HardwareTestDescription();
  c.allow_motion = allow_motion;
  c.duration = 0.5;
  return c;
}

// the robot plus raw views of its links (owned by the robot)
struct Rig {
  std::unique_ptr<HardwareRobot> robot;
  FakeArmLink* arm = nullptr;
  FakeGripperLink* gripper = nullptr;
};

Rig MakeRig(const FakeArmScript& arm_script = {}, int gripper_fail_at = -1, int tactile_stall_at = -1,
            const HardwareRobotConfig& config = TestConfig()) {
  auto arm = std::make_unique<FakeArmLink>(arm_script);
  auto gripper = std::make_unique<FakeGripperLink>(gripper_fail_at);
  Rig rig;
  rig.arm = arm.get();
  rig.gripper = gripper.get();
  rig.robot = std::make_unique<HardwareRobot>(std::move(arm), std::move(gripper),
                                              std::make_unique<FakeTactileLink>(tactile_stall_at), config);
  return rig;
}

INSTANTIATE_TEST_SUITE_P(
    HardwareRobot, RobotContractTest,
    ::testing::Values(RobotContractCase{
        "HardwareRobotOnFakeLinks",
        [] { return std::unique_ptr<RobotInterface>(MakeRig().robot.release()); },
        [] {
          FakeArmScript silent;
          silent.states_before_silence = 20;
          return std::unique_ptr<RobotInterface>(MakeRig(silent).robot.release());
        },
        200, 1e-9}),
    RobotContractName);

// Hold every tick until the robot stops saying kOk; the number of the read that ended it
int RunUntilNotOk(HardwareRobot& robot, IoStatus& status, Observation& obs, int max_reads = 200) {
  status = robot.Read(obs);
  int reads = 1;
  while (status == IoStatus::kOk && reads < max_reads) {
    status = robot.Write(Command::Hold());
    if (status != IoStatus::kOk) break;
    status = robot.Read(obs);
    ++reads;
  }
  return reads;
}

TEST(HardwareRobotTest, ConnectCapturesTheBaselineAndTheFirstReadIsTheStateAtConnect) {
  Rig rig = MakeRig();
  rig.robot->Connect();
  Observation obs;
  ASSERT_EQ(rig.robot->Read(obs), IoStatus::kOk);
  EXPECT_EQ(obs.time, 0.0);
  EXPECT_EQ(obs.tactile_baseline.s[0], 1000);
  EXPECT_TRUE(obs.tactile_fresh);
  EXPECT_NEAR(obs.tool_rotation, 0.0, 1e-12);
  EXPECT_EQ(rig.arm->motion_commands_sent(), 0u) << "the baseline capture only holds";
}

TEST(HardwareRobotTest, ToolRotationTurnsTheToolAboutTheGraspAxisAtTheSlopeRate) {
  Rig rig = MakeRig();
  rig.robot->Connect();
  Observation obs;
  ASSERT_EQ(rig.robot->Read(obs), IoStatus::kOk);
  Command turn;
  turn.arm_mode = ArmMode::kToolRotation;
  turn.tool_rotation = 0.2;
  for (int i = 0; i < 40; ++i) {
    ASSERT_EQ(rig.robot->Write(turn), IoStatus::kOk);
    ASSERT_EQ(rig.robot->Read(obs), IoStatus::kOk) << rig.robot->failure_reason();
  }
  EXPECT_NEAR(obs.tool_rotation, 0.2, 1e-3);
  EXPECT_GT(rig.arm->motion_commands_sent(), 10u);
  EXPECT_EQ(rig.robot->limits().stats().tool_rotation_holds, 0);
}

TEST(HardwareRobotTest, ADryRunWritesNoGripperRequest) {
  Rig rig = MakeRig({}, -1, -1, TestConfig(false));
  rig.robot->Connect();
  Observation obs;
  ASSERT_EQ(rig.robot->Read(obs), IoStatus::kOk);
  ASSERT_EQ(rig.robot->Write(Command::Gripper(200, 10, 10)), IoStatus::kOk);
  EXPECT_EQ(rig.gripper->writes(), 0);
  EXPECT_EQ(rig.robot->stats().gripper_writes_withheld, 1u);
}

TEST(HardwareRobotTest, NoArmStateInTwoCyclesStopsTheArmAndClosesTheGripper) {
  FakeArmScript silent;
  silent.states_before_silence = 15;
  Rig rig = MakeRig(silent);
  rig.robot->Connect();
  Observation obs;
  ASSERT_EQ(rig.robot->Read(obs), IoStatus::kOk);
  ASSERT_EQ(rig.robot->Write(Command::Gripper(120, 30, 40)), IoStatus::kOk);
  IoStatus status;
  RunUntilNotOk(*rig.robot, status, obs);
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_NE(std::strstr(rig.robot->failure_reason(), "at most 2 cycles, 20 ms, for the next state): fake arm: timed out"), nullptr)
      << rig.robot->failure_reason();
  EXPECT_NEAR(rig.arm->last_timeout(), 0.02, 1e-12);
  EXPECT_EQ(rig.arm->stops(), 1u);
  EXPECT_TRUE(rig.robot->stats().arm_stopped);
  EXPECT_TRUE(rig.robot->stats().gripper_closed);
  EXPECT_EQ(rig.gripper->last_request().r_pr, 255);
  EXPECT_EQ(rig.gripper->last_request().r_sp, 30) << "closes at the latest request's speed";
  EXPECT_EQ(rig.gripper->last_request().r_fr, 40);
}

TEST(HardwareRobotTest, NoTactileFrameInThreeTicksStops) {
  Rig rig = MakeRig({}, -1, 20);
  rig.robot->Connect();
  Observation obs;
  IoStatus status;
  const int reads = RunUntilNotOk(*rig.robot, status, obs);
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_NE(std::strstr(rig.robot->failure_reason(), "tactile: no fresh frame in 3 ticks"), nullptr)
      << rig.robot->failure_reason();
  // 5 baseline frames at Connect, 20 - 5 = 15 fresh ones after (the first read's is the baseline's), then 3 stale
  EXPECT_EQ(reads, 1 + 15 + 3);
  EXPECT_EQ(rig.arm->stops(), 1u);
  EXPECT_EQ(rig.gripper->last_request().r_pr, 255);
}

TEST(HardwareRobotTest, AFrameRateBelowTheTickRateCountsFramePeriods) {
  HardwareRobotConfig config = TestConfig();
  config.description.tactile_rate_hz = 50.0;  // a frame every second tick: 3 frame periods = 6 ticks
  Rig rig = MakeRig({}, -1, 20, config);
  rig.robot->Connect();
  Observation obs;
  IoStatus status;
  const int reads = RunUntilNotOk(*rig.robot, status, obs);
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_NE(std::strstr(rig.robot->failure_reason(), "no fresh frame in 6 ticks"), nullptr) << rig.robot->failure_reason();
  EXPECT_EQ(reads, 1 + 15 + 6);
}

TEST(HardwareRobotTest, AProtectiveStopFailsWithTheSafetyModesName) {
  FakeArmScript stop;
  stop.safety_mode_at_state = 12;
  stop.safety_mode = static_cast<std::int32_t>(UrSafetyMode::kProtectiveStop);
  Rig rig = MakeRig(stop);
  rig.robot->Connect();
  Observation obs;
  IoStatus status;
  RunUntilNotOk(*rig.robot, status, obs);
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_TRUE(obs.protective_stop);
  EXPECT_NE(std::strstr(rig.robot->failure_reason(), "PROTECTIVE_STOP (3)"), nullptr) << rig.robot->failure_reason();
}

TEST(HardwareRobotTest, AnEmergencyStopFailsWithTheSafetyModesName) {
  FakeArmScript stop;
  stop.safety_mode_at_state = 12;
  stop.safety_mode = static_cast<std::int32_t>(UrSafetyMode::kRobotEmergencyStop);
  Rig rig = MakeRig(stop);
  rig.robot->Connect();
  Observation obs;
  IoStatus status;
  RunUntilNotOk(*rig.robot, status, obs);
  EXPECT_NE(std::strstr(rig.robot->failure_reason(), "ROBOT_EMERGENCY_STOP"), nullptr) << rig.robot->failure_reason();
}

TEST(HardwareRobotTest, TheControlProgramsWatchdogFails) {
  FakeArmScript dog;
  dog.watchdog_at_state = 10;
  Rig rig = MakeRig(dog);
  rig.robot->Connect();
  Observation obs;
  IoStatus status;
  RunUntilNotOk(*rig.robot, status, obs);
  EXPECT_NE(std::strstr(rig.robot->failure_reason(), "watchdog"), nullptr) << rig.robot->failure_reason();
}

TEST(HardwareRobotTest, ABrokenGripperLinkStopsTheArm) {
  Rig rig = MakeRig({}, 12);
  rig.robot->Connect();
  Observation obs;
  IoStatus status;
  RunUntilNotOk(*rig.robot, status, obs);
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_NE(std::strstr(rig.robot->failure_reason(), "serial port gone"), nullptr) << rig.robot->failure_reason();
  EXPECT_EQ(rig.arm->stops(), 1u);
}

TEST(HardwareRobotTest, ConnectRefusesAnRtdeFrequencyBelowTheTickRate) {
  FakeArmScript slow;
  slow.frequency_hz = 50.0;
  Rig rig = MakeRig(slow);
  try {
    rig.robot->Connect();
    FAIL() << "connected at 50 Hz while ticking at 100 Hz";
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("grants 50"), std::string::npos) << e.what();
  }
}

// A CB3 streams every UR cycle (125 Hz) under a 100 Hz tick: the servo steps once per state package,
// each tick is the first package at or after its time, and the packages in between go out with the
// latest command (the fake arm reaches each target by the next package).
TEST(HardwareRobotTest, AtACb3sRateTheServoStepsOncePerStatePackage) {
  FakeArmScript cb3;
  cb3.frequency_hz = 125.0;
  Rig rig = MakeRig(cb3);
  rig.robot->Connect();
  Observation obs;
  ASSERT_EQ(rig.robot->Read(obs), IoStatus::kOk);
  const int start = rig.arm->states();  // the package tick 0 read
  const double rate = HardwareTestDescription().tool_rotation_rate;
  Command turn;
  turn.arm_mode = ArmMode::kToolRotation;
  turn.tool_rotation = 0.2;
  for (int k = 1; k <= 12; ++k) {
    ASSERT_EQ(rig.robot->Write(turn), IoStatus::kOk);
    ASSERT_EQ(rig.robot->Read(obs), IoStatus::kOk) << rig.robot->failure_reason();
    EXPECT_NEAR(obs.time, 0.01 * k, 1e-12) << "the tick's time";
    // tick k is package ceil(1.25 k) after tick 0's; one servo step (rate / 125 Hz) per package before it
    const int packages = static_cast<int>(std::ceil(1.25 * k - 1e-9));
    EXPECT_EQ(rig.arm->states() - start, packages) << "tick " << k;
    EXPECT_NEAR(obs.tool_rotation, packages * rate / 125.0, 1e-6) << "tick " << k;
  }
  EXPECT_EQ(rig.robot->stats().arm_cycles, static_cast<std::uint64_t>(rig.arm->states() - start))
      << "every package from tick 0's to the one before the latest tick's answered once";
  EXPECT_EQ(rig.arm->motion_commands_sent(), rig.robot->stats().arm_cycles);
}

// a gripper whose fingers stand on an object
class ClosedGripper final : public GripperLink {
 public:
  void Connect() override {}
  void Disconnect() noexcept override {}
  bool WriteRequest(const RobotiqGripperRequest&) noexcept override { return true; }
  bool ReadStatus(RobotiqGripperStatus& out) noexcept override {
    out = RobotiqGripperStatus{};
    out.g_gto = 1;
    out.g_obj = static_cast<std::uint8_t>(GripperObjectStatus::kStoppedClosing);
    return true;
  }
  const char* failure_reason() const noexcept override { return ""; }
};

TEST(HardwareRobotTest, ConnectRefusesFingersThatTouchSomething) {
  HardwareRobot robot(std::make_unique<FakeArmLink>(), std::make_unique<ClosedGripper>(),
                      std::make_unique<FakeTactileLink>(), TestConfig());
  try {
    robot.Connect();
    FAIL() << "connected with the fingers on an object";
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("gOBJ = 2"), std::string::npos) << e.what();
  }
}

TEST(HardwareRobotTest, TheControlLoopEndsWithTheRobotsReason) {
  FakeArmScript stop;
  stop.safety_mode_at_state = 30;
  stop.safety_mode = static_cast<std::int32_t>(UrSafetyMode::kSafeguardStop);
  Rig rig = MakeRig(stop);
  rig.robot->Connect();
  ControlLoop loop(*rig.robot);
  class Holder final : public Controller {
   public:
    ControllerInfo Info() const override { return {"hold", 100.0, false}; }
    void Reset(const RobotDescription&, const Observation&) override {}
    Command Step(const Observation&) noexcept override { return Command::Hold(); }
  } hold;
  ASSERT_EQ(loop.Start(hold), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  for (int i = 0; i < 100 && status == IoStatus::kOk; ++i) status = loop.Tick();
  EXPECT_EQ(status, IoStatus::kFailed);
  EXPECT_NE(std::strstr(loop.failure_reason(), "SAFEGUARD_STOP"), nullptr) << loop.failure_reason();
}

}  // namespace
}  // namespace slip::hw

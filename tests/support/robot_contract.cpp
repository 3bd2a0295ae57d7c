#include "tests/support/robot_contract.h"

#include <cmath>
#include <cstring>

#include "tests/support/allocation_counter.h"
#include "tests/support/heap_call_counter.h"

namespace slip::testing_support {

std::string RobotContractName(const ::testing::TestParamInfo<RobotContractCase>& info) { return info.param.name; }

namespace {

bool HasReason(const RobotInterface& robot) {
  const char* reason = robot.failure_reason();
  return reason != nullptr && std::strlen(reason) > 0;
}

// the first Read, then `cmd` every tick until the robot stops saying kOk (or max_ticks)
IoStatus RunToEnd(RobotInterface& robot, int max_ticks, Observation& obs, const Command& cmd = Command::Hold()) {
  IoStatus status = robot.Read(obs);
  for (int i = 0; i < max_ticks && status == IoStatus::kOk; ++i) {
    status = robot.Write(cmd);
    if (status == IoStatus::kOk) status = robot.Read(obs);
  }
  return status;
}

TEST_P(RobotContractTest, DescribeWorksBeforeAndAfterConnectWithTheSameRates) {
  std::unique_ptr<RobotInterface> robot = GetParam().make();
  const RobotDescription before = robot->Describe();
  robot->Connect();
  const RobotDescription after = robot->Describe();
  for (const RobotDescription* d : {&before, &after}) {
    EXPECT_GT(d->tick_rate_hz, 0.0);
    EXPECT_GT(d->tactile_rate_hz, 0.0);
    EXPECT_GT(d->joint_speed_limit, 0.0);
    EXPECT_GT(d->joint_acceleration_limit, 0.0);
    for (int j = 0; j < kArmJoints; ++j) EXPECT_LT(d->joint_lower[j], d->joint_upper[j]) << "joint " << j;
  }
  EXPECT_EQ(before.tick_rate_hz, after.tick_rate_hz);
  EXPECT_EQ(before.tactile_rate_hz, after.tactile_rate_hz);
  EXPECT_EQ(before.arm_control_rate_hz, after.arm_control_rate_hz);
}

TEST_P(RobotContractTest, ReadAndWriteFailWithAReasonWhenNotConnected) {
  std::unique_ptr<RobotInterface> robot = GetParam().make();
  Observation obs;
  EXPECT_EQ(robot->Write(Command::Hold()), IoStatus::kFailed);
  EXPECT_TRUE(HasReason(*robot));
  std::unique_ptr<RobotInterface> fresh = GetParam().make();
  EXPECT_EQ(fresh->Read(obs), IoStatus::kFailed);
  EXPECT_TRUE(HasReason(*fresh));
  std::unique_ptr<RobotInterface> closed = GetParam().make();
  closed->Connect();
  EXPECT_EQ(closed->Read(obs), IoStatus::kOk);
  closed->Disconnect();
  EXPECT_EQ(closed->Read(obs), IoStatus::kFailed);
  EXPECT_TRUE(HasReason(*closed));
}

TEST_P(RobotContractTest, FirstReadReturnsTheStateAtConnect) {
  std::unique_ptr<RobotInterface> robot = GetParam().make();
  robot->Connect();
  const RobotDescription d = robot->Describe();
  Observation obs;
  obs.time = -1.0;
  ASSERT_EQ(robot->Read(obs), IoStatus::kOk);
  EXPECT_STREQ(robot->failure_reason(), "");
  EXPECT_GE(obs.time, 0.0);
  EXPECT_LT(obs.time, 1.0 / d.tick_rate_hz);
  for (int j = 0; j < kArmJoints; ++j) {
    EXPECT_TRUE(std::isfinite(obs.joint_positions[j])) << "joint " << j;
    EXPECT_GE(obs.joint_positions[j], d.joint_lower[j]) << "joint " << j;
    EXPECT_LE(obs.joint_positions[j], d.joint_upper[j]) << "joint " << j;
  }
  EXPECT_FALSE(obs.protective_stop);
  EXPECT_EQ(obs.gripper.g_flt, 0);
}

TEST_P(RobotContractTest, EachReadAdvancesOneTick) {
  const RobotContractCase& c = GetParam();
  std::unique_ptr<RobotInterface> robot = c.make();
  robot->Connect();
  const double period = 1.0 / robot->Describe().tick_rate_hz;
  Observation obs;
  ASSERT_EQ(robot->Read(obs), IoStatus::kOk);
  IoStatus status = IoStatus::kOk;
  int reads = 0;
  for (; reads < c.max_ticks && status == IoStatus::kOk; ++reads) {
    const double before = obs.time;
    ASSERT_EQ(robot->Write(Command::Hold()), IoStatus::kOk);
    status = robot->Read(obs);
    ASSERT_NE(status, IoStatus::kFailed) << robot->failure_reason();
    ASSERT_NEAR(obs.time - before, period, c.time_tolerance) << "read " << reads;
  }
  EXPECT_EQ(status, IoStatus::kFinished) << "no end within " << c.max_ticks << " ticks";
  EXPECT_GT(reads, 1);
}

TEST_P(RobotContractTest, FinishedIsSticky) {
  const RobotContractCase& c = GetParam();
  std::unique_ptr<RobotInterface> robot = c.make();
  robot->Connect();
  Observation obs;
  ASSERT_EQ(RunToEnd(*robot, c.max_ticks, obs), IoStatus::kFinished);
  const double end = obs.time;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(robot->Read(obs), IoStatus::kFinished);
    EXPECT_EQ(robot->Write(Command::Hold()), IoStatus::kFinished);
  }
  EXPECT_EQ(obs.time, end) << "a Read after the end advanced the robot";
}

TEST_P(RobotContractTest, FailedIsStickyAndSaysWhy) {
  const RobotContractCase& c = GetParam();
  ASSERT_TRUE(c.make_failing) << "the case has no failing robot";
  std::unique_ptr<RobotInterface> robot = c.make_failing();
  robot->Connect();
  Observation obs;
  ASSERT_EQ(RunToEnd(*robot, c.max_ticks, obs, Command::Gripper(255, 255, 255)), IoStatus::kFailed);
  EXPECT_TRUE(HasReason(*robot));
  const double end = obs.time;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(robot->Read(obs), IoStatus::kFailed);
    EXPECT_EQ(robot->Write(Command::Hold()), IoStatus::kFailed);
    EXPECT_TRUE(HasReason(*robot));
  }
  EXPECT_EQ(obs.time, end) << "a Read after the failure advanced the robot";
}

TEST_P(RobotContractTest, ReadAndWriteDoNotAllocate) {
  const RobotContractCase& c = GetParam();
  std::unique_ptr<RobotInterface> robot = c.make();
  robot->Connect();
  Observation obs;
  ASSERT_EQ(robot->Read(obs), IoStatus::kOk);
  // every command kind: hold, a gripper request, servoj to where the arm is, a small tool rotation
  Command servo;
  servo.arm_mode = ArmMode::kServoJoints;
  Command turn;
  turn.arm_mode = ArmMode::kToolRotation;
  turn.tool_rotation = 0.01;
  const Command commands[] = {Command::Hold(), Command::Gripper(100, 50, 50), servo, turn};
  constexpr int kTicks = 40;
  const long before = Allocations();
  const long heap_before = HeapCalls();
  IoStatus status = IoStatus::kOk;
  for (int i = 0; i < kTicks && status == IoStatus::kOk; ++i) {
    Command cmd = commands[i % 4];
    if (cmd.arm_mode == ArmMode::kServoJoints) cmd.joint_targets = obs.joint_positions;
    status = robot->Write(cmd);
    if (status == IoStatus::kOk) status = robot->Read(obs);
    static_cast<void>(robot->failure_reason());
  }
  const long allocations = Allocations() - before;
  const long heap_calls = HeapCalls() - heap_before;
  EXPECT_EQ(status, IoStatus::kOk) << robot->failure_reason();
  EXPECT_EQ(allocations, 0) << "operator new in " << kTicks << " Write + Read pairs";
  EXPECT_EQ(heap_calls, 0) << "malloc/calloc/realloc in " << kTicks << " Write + Read pairs";
}

}  // namespace
}  // namespace slip::testing_support

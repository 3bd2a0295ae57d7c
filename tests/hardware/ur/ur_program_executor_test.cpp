#include "engine/hardware/ur/ur_program_executor.h"

#include <gtest/gtest.h>

namespace slip::hw {
namespace {

class UrProgramExecutorTest : public ::testing::Test {
 protected:
  UrInputRegisters r;
  UrControlProgramParams p;
  std::int32_t counter = 0;

  void Write(UrCommandWord command, double q0 = 0.0, bool count = true) {
    r.ints[24] = static_cast<std::int32_t>(command);
    if (count) r.ints[25] = ++counter;
    for (int i = 0; i < 6; ++i) r.doubles[static_cast<std::size_t>(24 + i)] = q0 + i;
  }
};

TEST_F(UrProgramExecutorTest, ServoJTakesTheTargetFromTheRegisters) {
  UrProgramExecutor e(p, r);
  Write(UrCommandWord::kServoJ, 0.5);
  const UrProgramCycle c = e.Step(r);
  EXPECT_EQ(c.state, UrProgramState::kRunning);
  EXPECT_EQ(c.motion, UrMotion::kServoJ);
  EXPECT_TRUE(c.executed_motion);
  EXPECT_EQ(c.q[0], 0.5);
  EXPECT_EQ(c.q[5], 5.5);
}

TEST_F(UrProgramExecutorTest, HoldKeepsServoingToTheLastTarget) {
  UrProgramExecutor e(p, r);
  Write(UrCommandWord::kHold);
  EXPECT_EQ(e.Step(r).motion, UrMotion::kHold);  // no target yet: stays still
  Write(UrCommandWord::kServoJ, 1.0);
  e.Step(r);
  Write(UrCommandWord::kHold, 9.0);  // hold ignores the registers' q
  const UrProgramCycle c = e.Step(r);
  EXPECT_EQ(c.motion, UrMotion::kServoJ);
  EXPECT_TRUE(c.has_target);
  EXPECT_EQ(c.q[0], 1.0);
}

TEST_F(UrProgramExecutorTest, StopExecutesStopjOnceThenStaysStopped) {
  UrProgramExecutor e(p, r);
  Write(UrCommandWord::kServoJ);
  e.Step(r);
  Write(UrCommandWord::kStop);
  UrProgramCycle c = e.Step(r);
  EXPECT_EQ(c.motion, UrMotion::kStop);
  EXPECT_TRUE(c.executed_motion);
  Write(UrCommandWord::kStop);
  c = e.Step(r);
  EXPECT_EQ(c.motion, UrMotion::kStop);
  EXPECT_FALSE(c.executed_motion);
  Write(UrCommandWord::kHold);
  EXPECT_EQ(e.Step(r).motion, UrMotion::kHold);  // the stop dropped the target
}

TEST_F(UrProgramExecutorTest, WatchdogTripsAfterNUnchangedCyclesAndLatches) {
  p.watchdog_cycles = 3;
  UrProgramExecutor e(p, r);
  Write(UrCommandWord::kServoJ);
  EXPECT_EQ(e.Step(r).state, UrProgramState::kRunning);
  EXPECT_EQ(e.Step(r).state, UrProgramState::kRunning);  // stale 1
  EXPECT_EQ(e.Step(r).state, UrProgramState::kRunning);  // stale 2
  const UrProgramCycle trip = e.Step(r);                  // stale 3
  EXPECT_TRUE(trip.watchdog_tripped);
  EXPECT_EQ(trip.state, UrProgramState::kWatchdogStop);
  EXPECT_EQ(trip.motion, UrMotion::kStop);
  Write(UrCommandWord::kServoJ);  // counting again does not restart it
  const UrProgramCycle after = e.Step(r);
  EXPECT_EQ(after.state, UrProgramState::kWatchdogStop);
  EXPECT_EQ(after.motion, UrMotion::kStop);
  EXPECT_FALSE(after.watchdog_tripped);
  EXPECT_EQ(e.state(), UrProgramState::kWatchdogStop);
}

TEST_F(UrProgramExecutorTest, ACountingBridgeNeverTripsIt) {
  p.watchdog_cycles = 1;
  UrProgramExecutor e(p, r);
  for (int i = 0; i < 100; ++i) {
    Write(UrCommandWord::kServoJ);
    EXPECT_EQ(e.Step(r).state, UrProgramState::kRunning);
  }
}

TEST_F(UrProgramExecutorTest, UnknownCommandWordsHold) {
  UrProgramExecutor e(p, r);
  r.ints[24] = 77;
  r.ints[25] = 1;
  EXPECT_EQ(e.Step(r).motion, UrMotion::kHold);
}

}  // namespace
}  // namespace slip::hw

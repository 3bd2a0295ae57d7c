// keyboard: queued events applied in order at the next Step; holds without events; thread-safe.

#include "controllers/keyboard/keyboard_controller.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "tests/controllers/synthetic_observations.h"

namespace slip {
namespace {

TEST(KeyboardControllerTest, AppliesQueuedEventsAndOtherwiseHolds) {
  auto obs = testing::MakeObservations({}, 50);
  obs[20].gripper.g_pr = 255;  // the full close is in effect and stopped on the object at gPO 200
  KeyboardController k{KeyboardConfig{}};
  k.Reset(RobotDescription{}, obs[0]);
  Command c = k.Step(obs[1]);
  EXPECT_FALSE(c.gripper_write);
  EXPECT_EQ(c.arm_mode, ArmMode::kHold);
  ASSERT_TRUE(k.Push(KeyboardEvent::kCloseFully));
  c = k.Step(obs[2]);
  EXPECT_TRUE(c.gripper_write);
  EXPECT_EQ(c.gripper_position, 255);
  EXPECT_EQ(c.gripper_force, 255);
  // after the fingers stopped on the object (gPO 200), "open one unit" moves from gPO
  k.Push(KeyboardEvent::kOpenUnit);
  k.Push(KeyboardEvent::kOpenUnit);
  c = k.Step(obs[20]);
  EXPECT_EQ(c.gripper_position, 198);
  k.Push(KeyboardEvent::kCloseUnit);
  k.Push(KeyboardEvent::kSlope);
  c = k.Step(obs[21]);
  EXPECT_EQ(c.gripper_position, 199);
  EXPECT_EQ(c.arm_mode, ArmMode::kToolRotation);
  EXPECT_NEAR(c.tool_rotation, 10.0 * M_PI / 180.0, 1e-12);
  k.Push(KeyboardEvent::kTurnPlus);
  c = k.Step(obs[22]);
  EXPECT_NEAR(c.tool_rotation, 15.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(c.gripper_write);
  c = k.Step(obs[23]);
  EXPECT_EQ(c.arm_mode, ArmMode::kHold);
  EXPECT_EQ(k.pending(), 0);
}

TEST(KeyboardControllerTest, AFullQueueRefusesEvents) {
  KeyboardController k{KeyboardConfig{}};
  k.Reset(RobotDescription{}, Observation{});
  for (int i = 0; i < KeyboardController::kQueueCapacity; ++i) ASSERT_TRUE(k.Push(KeyboardEvent::kTurnMinus));
  EXPECT_FALSE(k.Push(KeyboardEvent::kTurnMinus));
  k.Step(Observation{});
  EXPECT_TRUE(k.Push(KeyboardEvent::kTurnMinus));
}

TEST(KeyboardControllerTest, EventsFromOtherThreadsAreAllApplied) {
  // two threads push +1 turns while the control thread steps; every accepted event is applied once
  KeyboardConfig config;
  config.turn_step = 1e-4;
  KeyboardController k{config};
  k.Reset(RobotDescription{}, Observation{});
  std::atomic<int> accepted{0}, finished{0};
  auto producer = [&] {
    for (int i = 0; i < 2000; ++i)
      if (k.Push(KeyboardEvent::kTurnPlus)) ++accepted;
    ++finished;
  };
  double rotation = 0.0;
  auto step = [&] {
    const Command c = k.Step(Observation{});
    if (c.arm_mode == ArmMode::kToolRotation) rotation = c.tool_rotation;
  };
  std::thread a(producer), b(producer);
  while (finished.load() < 2) step();
  a.join();
  b.join();
  step();  // drains what is left
  EXPECT_EQ(k.pending(), 0);
  EXPECT_GT(accepted.load(), 0);
  EXPECT_NEAR(rotation, accepted.load() * 1e-4, 1e-9);
}

}  // namespace
}  // namespace slip

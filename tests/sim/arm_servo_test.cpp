// The UR-like servo reference: cycle latching, speed and acceleration limits, exact arrival.

#include "engine/sim/arm_servo.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slip {
namespace {

ArmServoConfig TwoJoints() {
  ArmServoConfig c;
  c.control_period = 0.008;
  c.acceleration_limit = 10.0;
  c.velocity_limits = {M_PI, M_PI};
  c.effort_limits = {150.0, 28.0};
  return c;
}

TEST(ArmServoTest, ReachesThePositionTargetWithinTheLimits) {
  ArmServo servo(TwoJoints());
  servo.Reset({0.0, 0.0});
  servo.CommandPosition({2.0, -0.5});
  const double dt = 0.001;
  double last_v = 0.0, max_v = 0.0;
  for (int i = 0; i < 3000; ++i) {
    servo.Advance(dt);
    const double v = servo.reference_velocity()[0];
    EXPECT_LE(std::abs(v), M_PI + 1e-12);
    EXPECT_LE(std::abs(v - last_v), 10.0 * dt + 1e-12);
    max_v = std::max(max_v, std::abs(v));
    last_v = v;
  }
  EXPECT_NEAR(servo.reference_position()[0], 2.0, 1e-6);
  EXPECT_NEAR(servo.reference_position()[1], -0.5, 1e-6);
  EXPECT_NEAR(servo.reference_velocity()[0], 0.0, 1e-6);
  // a 2 rad move at 10 rad/s^2 tops out at sqrt(2 a d / 2) = 3.16 rad/s: capped by the speed limit
  EXPECT_NEAR(max_v, M_PI, 1e-6);
}

TEST(ArmServoTest, CommandsTakeEffectOnlyAtTheControlCycle) {
  ArmServo servo(TwoJoints());
  servo.Reset({0.0, 0.0});
  servo.Advance(0.001);  // the cycle started at t = 0
  servo.CommandVelocity({1.0, 0.0});
  for (int i = 0; i < 6; ++i) {
    servo.Advance(0.001);  // t = 2..7 ms: still the old (hold) command
    EXPECT_EQ(servo.reference_velocity()[0], 0.0);
  }
  servo.Advance(0.001);  // t = 8 ms: latched
  EXPECT_GT(servo.reference_velocity()[0], 0.0);
}

TEST(ArmServoTest, VelocityModeIsClampedToTheJointSpeed) {
  ArmServo servo(TwoJoints());
  servo.Reset({0.0, 0.0});
  servo.CommandVelocity({10.0, -10.0});
  for (int i = 0; i < 2000; ++i) servo.Advance(0.001);
  EXPECT_NEAR(servo.reference_velocity()[0], M_PI, 1e-9);
  EXPECT_NEAR(servo.reference_velocity()[1], -M_PI, 1e-9);
}

TEST(ArmServoTest, RejectsWrongJointCounts) {
  ArmServo servo(TwoJoints());
  EXPECT_THROW(servo.CommandPosition({1.0}), std::invalid_argument);
  EXPECT_THROW(servo.Reset({1.0, 2.0, 3.0}), std::invalid_argument);
}

}  // namespace
}  // namespace slip

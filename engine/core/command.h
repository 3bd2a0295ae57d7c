#pragma once
// What a controller asks of the robot each control tick.

#include <array>
#include <cstdint>

#include "engine/core/observation.h"

namespace slip {

enum class ArmMode : std::uint8_t {
  kHold,          ///< keep the latest target
  kServoJoints,   ///< servoj to `joint_targets` (the UR servo limits speed and acceleration)
  kToolRotation,  ///< turn the tool about the grasp axis (through the pad midpoint) to `tool_rotation`
};

struct Command {
  ArmMode arm_mode = ArmMode::kHold;
  std::array<double, kArmJoints> joint_targets{};  ///< [rad] for kServoJoints
  double tool_rotation = 0.0;                      ///< [rad] for kToolRotation, from the start pose
  bool gripper_write = false;                      ///< write the three request registers this tick
  std::uint8_t gripper_position = 0;               ///< rPR 0..255 (255 = closed)
  std::uint8_t gripper_speed = 0;                  ///< rSP 0..255 (20..150 mm/s)
  std::uint8_t gripper_force = 0;                  ///< rFR 0..255 (20..235 N)

  static Command Hold() { return {}; }
  static Command Gripper(std::uint8_t position, std::uint8_t speed, std::uint8_t force) {
    Command c;
    c.gripper_write = true;
    c.gripper_position = position;
    c.gripper_speed = speed;
    c.gripper_force = force;
    return c;
  }
};

}  // namespace slip

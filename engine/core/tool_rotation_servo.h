#pragma once
// The robot side of ArmMode::kToolRotation: turns the tool about the grasp axis (through the pads'
// midpoint) to a commanded angle from the start pose, as servoj joint targets from the UR kinematics.
// A RobotInterface owns one and calls Update once per UR control cycle (the simulator at its UR
// cycle, the hardware bridge from its RTDE loop).
//
// Per cycle the rotation moves toward the target by at most tool_rotation_rate / arm_control_rate_hz;
// that step shrinks where a joint would move faster than joint_speed_limit, and a target the
// kinematics cannot reach or that leaves the joint limits keeps the previous target (the arm holds).
// The acceleration limit is the UR servo's: it takes the targets within joint_acceleration_limit.

#include <Eigen/Geometry>
#include <array>

#include "engine/core/robot_description.h"
#include "engine/core/ur_kinematics.h"

namespace slip {

using JointArray = std::array<double, kArmJoints>;

class ToolRotationServo {
 public:
  ToolRotationServo(const RobotDescription& robot, const UrKinematics& kinematics);

  /// A new episode: tool0 starts at X_BT_start [m] (the arm base frame), the joints at q [rad];
  /// rotation and target 0, inactive.
  void Reset(const Eigen::Isometry3d& X_BT_start, const JointArray& q) noexcept;
  /// Turn to `angle` [rad] from the start pose (activates the servo; the rotation goes on from where
  /// it was, also after joint commands in between).
  void SetTarget(double angle) noexcept;
  /// Stops producing targets (joint commands took over); the rotation reached so far is kept.
  void Deactivate() noexcept { active_ = false; }

  /// One UR control cycle: the next servoj target from the current joints q [rad] (the nearest IK
  /// solution). Returns false while inactive (nothing to send).
  bool Update(const JointArray& q, JointArray& target) noexcept;

  bool active() const noexcept { return active_; }
  double target() const noexcept { return target_; }      ///< [rad]
  double rotation() const noexcept { return rotation_; }  ///< [rad] the rotation the latest target turns to
  /// Cycles whose step the speed limit shrank (or held), and cycles held for an unreachable target.
  int speed_limited_cycles() const noexcept { return speed_limited_; }
  int unreachable_cycles() const noexcept { return unreachable_; }

 private:
  bool Solve(double rotation, const JointVector& q, JointVector& out) const noexcept;

  RobotDescription robot_;
  UrKinematics kinematics_;
  double period_ = 0.008;               // [s] UR control cycle
  Eigen::Isometry3d X_BT_start_ = Eigen::Isometry3d::Identity();
  JointArray last_target_{};            // [rad]
  double target_ = 0.0;                 // [rad]
  double rotation_ = 0.0;               // [rad]
  bool active_ = false;
  bool first_cycle_ = true;             // the first cycle after activation starts from the joints
  int speed_limited_ = 0;
  int unreachable_ = 0;
};

}  // namespace slip

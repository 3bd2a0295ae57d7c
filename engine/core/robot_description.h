#pragma once
// What the robot looks like to a controller and to the robot-side code (the tool rotation servo, the
// safety filter): fixed for an episode. A RobotInterface fills it from its own sources: the joint
// limits and speeds from the arm's URDF, the grasp frame from the gripper's pad frames.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>

#include "engine/core/observation.h"

namespace slip {

/// One arm joint's limits as a URDF <limit> element gives them.
struct ArmJointLimits {
  double lower = 0.0;      ///< [rad]
  double upper = 0.0;      ///< [rad]
  double velocity = 0.0;   ///< [rad/s]; 0 = none given
};

struct RobotDescription {
  std::string arm = "ur5";
  std::string gripper = "robotiq_2f85_tactile";
  double tick_rate_hz = 100.0;             ///< [Hz] RobotInterface::Read returns every 1 / tick_rate_hz s
  double arm_control_rate_hz = 125.0;      ///< [Hz] UR control cycle (125 CB3, 500 e-Series)
  double tactile_rate_hz = 100.0;          ///< [Hz] tactile frame rate
  std::array<double, kArmJoints> joint_lower{}, joint_upper{};  ///< [rad]
  double joint_speed_limit = M_PI;         ///< [rad/s] every joint (the smallest of the joints' limits)
  double joint_acceleration_limit = 14.0;  ///< [rad/s^2] every joint (the UR servo's)
  /// [m] the grasp frame in tool0: origin at the pads' midpoint, x = the grasp axis (from pad 1 to
  /// pad 0, positive tool rotation swings the object away from the palm), z = the object's upright
  /// direction at the start pose
  Eigen::Isometry3d X_tool_grasp = Eigen::Isometry3d::Identity();
  /// [rad/s] how fast a kToolRotation command turns the tool about the grasp axis (the initial slope)
  double tool_rotation_rate = 1.0;
};

/// Sets the joint limits and the common speed limit (the smallest velocity given; joints without one
/// do not count, and none given keeps `d.joint_speed_limit`).
void SetArmJointLimits(RobotDescription& d, const std::array<ArmJointLimits, kArmJoints>& joints);

}  // namespace slip

#pragma once
// What a controller sees each control tick: what the real robot provides, nothing of the simulator's truth.

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>

#include "engine/core/robotiq_registers.h"
#include "engine/core/tactile_frame.h"

namespace slip {

constexpr int kArmJoints = 6;  ///< UR5 joints in RTDE order (base, shoulder, elbow, wrist 1..3)

/// The explicitly named ground-truth channel. Filled only for controllers whose ControllerInfo sets
/// `reads_oracle` (the oracle baseline); NaN for every other controller, and every output of a run
/// with an oracle controller says so.
struct OracleChannel {
  double in_hand_angle = std::numeric_limits<double>::quiet_NaN();  ///< [rad] true angle, 0 = upright
};

struct Observation {
  double time = 0.0;                                  ///< [s] robot clock since the episode start
  std::array<double, kArmJoints> joint_positions{};   ///< [rad] RTDE actual_q
  std::array<double, kArmJoints> joint_velocities{};  ///< [rad/s] RTDE actual_qd
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();  ///< tool0 in the arm base (actual_TCP_pose) [m]
  /// [rad] the tool's rotation about the grasp axis since the episode start, from the TCP pose
  /// (what a UR program computes from actual_TCP_pose; positive turns the object's slip direction)
  double tool_rotation = 0.0;
  RobotiqGripperStatus gripper;                       ///< 2F-85 status registers
  TactileFrame tactile;                               ///< latest frame of both fingertips
  bool tactile_fresh = false;                         ///< a new frame arrived since the previous tick
  TactileFrame tactile_baseline;                      ///< frame captured with the gripper open (no contact)
  bool protective_stop = false;                       ///< the arm stopped itself (limits exceeded)
  OracleChannel oracle;                               ///< ground truth, for the oracle baseline only
};

}  // namespace slip

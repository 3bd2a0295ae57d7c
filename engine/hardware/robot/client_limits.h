#pragma once
// The bridge's own limits on every servoj target, whatever the controller (and the control loop's
// safety filter) asked: the last check before a joint target leaves the host. Per RTDE cycle:
// - joint speed (RobotDescription): the step from the previous target is shortened to what the speed
//   limit allows (the arm is never asked to move faster);
// - joint acceleration (RobotDescription), measured: while the arm's measured joint velocities
//   (RTDE actual_qd) changed faster than the limit (+10 % for the measurement) in the latest cycle, no
//   new target is sent; the arm holds. The UR servo keeps the acceleration of a normal target stream
//   itself (a slope starts with a velocity step, as in the simulator), so this bites only when the
//   arm itself accelerates harder than it may;
// - the joint limits, a workspace box around the start TCP position and the largest tool rotation
//   about the grasp axis: a target outside any of them is not sent; the arm holds its latest target.
// Each hit is counted; the latest one is kept as one line (fixed buffer: no allocation).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "engine/core/robot_description.h"
#include "engine/core/ur_kinematics.h"

namespace slip::hw {

using JointTargets = std::array<double, kArmJoints>;

struct ClientLimitsConfig {
  double workspace_half_extent = 0.35;  ///< [m] half side of the box around the start TCP position
  double max_tool_rotation = M_PI;      ///< [rad] largest |tool rotation about the grasp axis| from the start
};

struct ClientLimitStats {
  std::int64_t speed_limited = 0;         ///< cycles whose step the joint speed limit shortened
  std::int64_t acceleration_holds = 0;    ///< cycles held while the measured acceleration was too high
  std::int64_t joint_limit_holds = 0;     ///< targets outside the joint limits (held)
  std::int64_t workspace_holds = 0;       ///< targets whose TCP leaves the workspace box (held)
  std::int64_t tool_rotation_holds = 0;   ///< targets turning the tool past the largest rotation (held)
  std::int64_t non_finite_holds = 0;      ///< targets with NaN or inf (held)
  std::int64_t total() const {
    return speed_limited + acceleration_holds + joint_limit_holds + workspace_holds + tool_rotation_holds +
           non_finite_holds;
  }
};

class ClientLimits {
 public:
  /// `cycle_hz` [Hz]: how often Apply is called (the RTDE cycle the targets go out at).
  ClientLimits(const RobotDescription& robot, const ClientLimitsConfig& config, double cycle_hz,
               const UrKinematics& kinematics = UrKinematics());

  /// A new episode: the arm at q [rad] with tool0 at X_BT_start [m] (the box's centre), at rest.
  void Reset(const Eigen::Isometry3d& X_BT_start, const JointTargets& q) noexcept;
  /// The arm's measured joint velocities qd [rad/s] of the cycle just read (once per cycle).
  void Measure(const JointTargets& qd) noexcept;
  /// Checks `target` [rad] (shortening it in place for speed and acceleration, from the latest target
  /// sent); true to send it, false to hold. `time` [s] goes into the log line.
  bool Apply(JointTargets& target, double time) noexcept;

  const ClientLimitStats& stats() const noexcept { return stats_; }
  /// [rad/s^2] the largest joint acceleration measured in the latest cycle.
  double measured_acceleration() const noexcept { return measured_acceleration_; }
  /// The latest limit hit as one line ("" while none).
  const char* last_event() const noexcept { return last_event_; }

 private:
  void Log(double time, const char* format, ...) noexcept __attribute__((format(printf, 3, 4)));

  RobotDescription robot_;
  ClientLimitsConfig config_;
  UrKinematics kinematics_;
  double period_ = 0.01;                   // [s]
  Eigen::Vector3d p_start_ = Eigen::Vector3d::Zero();   // [m] TCP position at the start
  Eigen::Matrix3d R_start_ = Eigen::Matrix3d::Identity();
  JointTargets last_{};                    // [rad] the latest target sent
  JointTargets qd_{};                      // [rad/s] measured in the latest cycle
  double measured_acceleration_ = 0.0;     // [rad/s^2] the largest joint's, latest cycle
  bool have_qd_ = false;
  ClientLimitStats stats_;
  char last_event_[200] = "";
};

}  // namespace slip::hw

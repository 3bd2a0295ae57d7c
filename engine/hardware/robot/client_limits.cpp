#include "engine/hardware/robot/client_limits.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "engine/core/grasp_frame.h"

namespace slip::hw {

ClientLimits::ClientLimits(const RobotDescription& robot, const ClientLimitsConfig& config, double cycle_hz,
                           const UrKinematics& kinematics)
    : robot_(robot), config_(config), kinematics_(kinematics), period_(1.0 / cycle_hz) {}

void ClientLimits::Reset(const Eigen::Isometry3d& X_BT_start, const JointTargets& q) noexcept {
  p_start_ = X_BT_start.translation();
  R_start_ = X_BT_start.linear();
  last_ = q;
  velocity_.fill(0.0);
  stats_ = ClientLimitStats{};
  last_event_[0] = '\0';
}

void ClientLimits::NoteHold() noexcept { velocity_.fill(0.0); }

void ClientLimits::Log(double time, const char* format, ...) noexcept {
  int n = std::snprintf(last_event_, sizeof(last_event_), "t = %.3f s: ", time);
  if (n < 0 || n >= static_cast<int>(sizeof(last_event_))) return;
  va_list args;
  va_start(args, format);
  std::vsnprintf(last_event_ + n, sizeof(last_event_) - n, format, args);
  va_end(args);
}

bool ClientLimits::Apply(JointTargets& target, double time) noexcept {
  for (int j = 0; j < kArmJoints; ++j)
    if (!std::isfinite(target[j])) {
      ++stats_.non_finite_holds;
      Log(time, "joint %d target is not finite: held", j);
      NoteHold();
      return false;
    }
  for (int j = 0; j < kArmJoints; ++j)
    if (target[j] < robot_.joint_lower[j] || target[j] > robot_.joint_upper[j]) {
      ++stats_.joint_limit_holds;
      Log(time, "joint %d target %.4f rad outside its limits [%.4f, %.4f]: held", j, target[j], robot_.joint_lower[j],
          robot_.joint_upper[j]);
      NoteHold();
      return false;
    }
  // speed, then acceleration while speeding up (slowing down is never limited: a hold is one)
  const double v_max = robot_.joint_speed_limit;
  const double dv_max = robot_.joint_acceleration_limit * period_;
  bool speed = false, acceleration = false;
  JointTargets v{};
  for (int j = 0; j < kArmJoints; ++j) {
    v[j] = (target[j] - last_[j]) / period_;
    if (std::abs(v[j]) > v_max) {
      v[j] = std::copysign(v_max, v[j]);
      speed = true;
    }
    if (std::abs(v[j]) > std::abs(velocity_[j]) && std::abs(v[j] - velocity_[j]) > dv_max) {
      v[j] = velocity_[j] + std::copysign(dv_max, v[j] - velocity_[j]);
      acceleration = true;
    }
  }
  JointTargets limited{};
  for (int j = 0; j < kArmJoints; ++j) limited[j] = last_[j] + v[j] * period_;
  // where it would take the tool: the box around the start position, the rotation about the grasp axis
  const Eigen::Isometry3d X_BT = kinematics_.Forward(Eigen::Map<const JointVector>(limited.data()));
  const Eigen::Vector3d offset = X_BT.translation() - p_start_;
  if (offset.cwiseAbs().maxCoeff() > config_.workspace_half_extent) {
    ++stats_.workspace_holds;
    Log(time, "TCP target (%.3f, %.3f, %.3f) m from the start leaves the %.3f m workspace box: held", offset.x(),
        offset.y(), offset.z(), config_.workspace_half_extent);
    NoteHold();
    return false;
  }
  const double turn = ToolRotationAboutGraspAxis(R_start_, X_BT.linear(), robot_.X_tool_grasp);
  if (std::abs(turn) > config_.max_tool_rotation) {
    ++stats_.tool_rotation_holds;
    Log(time, "tool rotation %.2f deg past the largest, %.2f deg: held", turn * 180.0 / M_PI,
        config_.max_tool_rotation * 180.0 / M_PI);
    NoteHold();
    return false;
  }
  if (speed) {
    ++stats_.speed_limited;
    Log(time, "joint speed limit %.3f rad/s: step shortened", v_max);
  }
  if (acceleration) {
    ++stats_.acceleration_limited;
    Log(time, "joint acceleration limit %.3f rad/s^2: step shortened", robot_.joint_acceleration_limit);
  }
  target = limited;
  last_ = limited;
  velocity_ = v;
  return true;
}

}  // namespace slip::hw

#include "engine/hardware/robot/client_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "engine/core/grasp_frame.h"

namespace slip::hw {

ClientLimits::ClientLimits(const RobotDescription& robot, const ClientLimitsConfig& config, double cycle_hz,
                           const UrKinematics& kinematics)
    : robot_(robot), config_(config), kinematics_(kinematics), period_(1.0 / cycle_hz) {}

namespace {

constexpr double kMeasurementTolerance = 1.1;  // measured accelerations up to 10 % over the limit pass

}  // namespace

void ClientLimits::Reset(const Eigen::Isometry3d& X_BT_start, const JointTargets& q) noexcept {
  p_start_ = X_BT_start.translation();
  R_start_ = X_BT_start.linear();
  last_ = q;
  qd_.fill(0.0);
  have_qd_ = false;
  measured_acceleration_ = 0.0;
  stats_ = ClientLimitStats{};
  last_event_[0] = '\0';
}

void ClientLimits::Measure(const JointTargets& qd) noexcept {
  measured_acceleration_ = 0.0;
  if (have_qd_)
    for (int j = 0; j < kArmJoints; ++j)
      measured_acceleration_ = std::max(measured_acceleration_, std::abs(qd[j] - qd_[j]) / period_);
  qd_ = qd;
  have_qd_ = true;
}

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
      return false;
    }
  for (int j = 0; j < kArmJoints; ++j)
    if (target[j] < robot_.joint_lower[j] || target[j] > robot_.joint_upper[j]) {
      ++stats_.joint_limit_holds;
      Log(time, "joint %d target %.4f rad outside its limits [%.4f, %.4f]: held", j, target[j], robot_.joint_lower[j],
          robot_.joint_upper[j]);
      return false;
    }
  if (measured_acceleration_ > kMeasurementTolerance * robot_.joint_acceleration_limit) {
    ++stats_.acceleration_holds;
    Log(time, "the arm accelerated at %.2f rad/s^2, limit %.2f rad/s^2: held", measured_acceleration_,
        robot_.joint_acceleration_limit);
    return false;
  }
  // speed: the step from the latest target, shortened per joint
  const double step_max = robot_.joint_speed_limit * period_;
  bool speed = false;
  JointTargets limited = target;
  for (int j = 0; j < kArmJoints; ++j) {
    const double step = target[j] - last_[j];
    if (std::abs(step) > step_max) {
      limited[j] = last_[j] + std::copysign(step_max, step);
      speed = true;
    }
  }
  // where it would take the tool: the box around the start position, the rotation about the grasp axis
  const Eigen::Isometry3d X_BT = kinematics_.Forward(Eigen::Map<const JointVector>(limited.data()));
  const Eigen::Vector3d offset = X_BT.translation() - p_start_;
  if (offset.cwiseAbs().maxCoeff() > config_.workspace_half_extent) {
    ++stats_.workspace_holds;
    Log(time, "TCP target (%.3f, %.3f, %.3f) m from the start leaves the %.3f m workspace box: held", offset.x(),
        offset.y(), offset.z(), config_.workspace_half_extent);
    return false;
  }
  const double turn = ToolRotationAboutGraspAxis(R_start_, X_BT.linear(), robot_.X_tool_grasp);
  if (std::abs(turn) > config_.max_tool_rotation) {
    ++stats_.tool_rotation_holds;
    Log(time, "tool rotation %.2f deg past the largest, %.2f deg: held", turn * 180.0 / M_PI,
        config_.max_tool_rotation * 180.0 / M_PI);
    return false;
  }
  if (speed) {
    ++stats_.speed_limited;
    Log(time, "joint speed limit %.3f rad/s: step shortened", robot_.joint_speed_limit);
  }
  target = limited;
  last_ = limited;
  return true;
}

}  // namespace slip::hw

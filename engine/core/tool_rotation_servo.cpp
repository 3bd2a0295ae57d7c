#include "engine/core/tool_rotation_servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/core/grasp_frame.h"

namespace slip {
namespace {

constexpr int kShrinkRounds = 4;

// the largest joint move between two joint vectors [rad]
double LargestStep(const JointVector& a, const JointArray& b) {
  double m = 0.0;
  for (int j = 0; j < kArmJoints; ++j) m = std::max(m, std::abs(a(j) - b[j]));
  return m;
}

}  // namespace

ToolRotationServo::ToolRotationServo(const RobotDescription& robot, const UrKinematics& kinematics)
    : robot_(robot), kinematics_(kinematics) {
  if (!(robot_.arm_control_rate_hz > 0.0) || !(robot_.tool_rotation_rate > 0.0) || !(robot_.joint_speed_limit > 0.0))
    throw std::invalid_argument("ToolRotationServo: control rate, tool rotation rate and joint speed limit must be > 0");
  period_ = 1.0 / robot_.arm_control_rate_hz;
}

void ToolRotationServo::Reset(const Eigen::Isometry3d& X_BT_start, const JointArray& q) noexcept {
  X_BT_start_ = X_BT_start;
  last_target_ = q;
  target_ = 0.0;
  rotation_ = 0.0;
  active_ = false;
  first_cycle_ = true;
  speed_limited_ = 0;
  unreachable_ = 0;
}

void ToolRotationServo::SetTarget(double angle) noexcept {
  if (!active_) first_cycle_ = true;
  active_ = true;
  target_ = angle;
}

bool ToolRotationServo::Solve(double rotation, const JointVector& q, JointVector& out) const noexcept {
  const auto solution = kinematics_.InverseNearest(ToolPoseTurnedAboutGraspAxis(X_BT_start_, robot_.X_tool_grasp, rotation), q);
  if (!solution) return false;
  for (int j = 0; j < kArmJoints; ++j)
    if (!((*solution)(j) >= robot_.joint_lower[j] && (*solution)(j) <= robot_.joint_upper[j])) return false;
  out = *solution;
  return true;
}

bool ToolRotationServo::Update(const JointArray& q, JointArray& target) noexcept {
  if (!active_) return false;
  // after (re)activation the arm's joints are where the steps start
  if (first_cycle_) last_target_ = q;
  first_cycle_ = false;
  target = last_target_;
  const JointVector q_now = Eigen::Map<const JointVector>(q.data());
  // the rotation's step this cycle, at the slope rate
  const double step_max = robot_.tool_rotation_rate * period_;
  double next = rotation_ + std::clamp(target_ - rotation_, -step_max, step_max);
  JointVector solution;
  if (!Solve(next, q_now, solution)) {
    ++unreachable_;
    return true;
  }
  // no joint faster than the speed limit: shrink the step (a few secant-like rounds, the joints being
  // nearly linear in a small rotation), hold if it is still too fast
  const double joint_step_max = robot_.joint_speed_limit * period_;
  double largest = LargestStep(solution, last_target_);
  if (largest > joint_step_max) {
    ++speed_limited_;
    for (int round = 0; round < kShrinkRounds && largest > joint_step_max; ++round) {
      next = rotation_ + (next - rotation_) * (0.999 * joint_step_max / largest);
      if (!Solve(next, q_now, solution)) return true;
      largest = LargestStep(solution, last_target_);
    }
    if (largest > joint_step_max) return true;
  }
  rotation_ = next;
  for (int j = 0; j < kArmJoints; ++j) last_target_[j] = solution(j);
  target = last_target_;
  return true;
}

}  // namespace slip

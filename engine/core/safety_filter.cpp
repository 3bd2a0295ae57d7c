#include "engine/core/safety_filter.h"

#include <algorithm>
#include <cmath>

namespace slip {
namespace {

// slack for a target that moves at exactly the speed limit (rounding of the controller's arithmetic)
constexpr double kStepSlack = 1e-9;

bool Finite(const std::array<double, kArmJoints>& q) {
  return std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

SafetyFilter::SafetyFilter(const RobotDescription& robot)
    : robot_(robot), max_step_(robot.joint_speed_limit / robot.tick_rate_hz) {}

Command SafetyFilter::Apply(const Command& cmd, const Observation& obs) noexcept {
  Command out = cmd;
  // non-finite arm targets or measurements: hold the arm, drop the goal, keep the gripper request
  const bool moving = cmd.arm_mode != ArmMode::kHold || goal_mode_ != ArmMode::kHold;
  const bool finite = std::isfinite(cmd.tool_rotation) && Finite(cmd.joint_targets) &&
                      std::isfinite(obs.tool_rotation) && Finite(obs.joint_positions);
  if (moving && !finite) {
    ++stats_.rejected_non_finite;
    out.arm_mode = ArmMode::kHold;
    out.joint_targets = {};
    out.tool_rotation = 0.0;
    goal_mode_ = ArmMode::kHold;
    return out;
  }
  // a new goal, inside the limits
  if (cmd.arm_mode == ArmMode::kServoJoints) {
    for (int j = 0; j < kArmJoints; ++j) {
      goal_joints_[j] = std::clamp(cmd.joint_targets[j], robot_.joint_lower[j], robot_.joint_upper[j]);
      if (goal_joints_[j] != cmd.joint_targets[j]) ++stats_.clamped_joints;
    }
  }
  if (cmd.arm_mode == ArmMode::kToolRotation) goal_tool_rotation_ = std::clamp(cmd.tool_rotation, -M_PI, M_PI);
  if (cmd.arm_mode != ArmMode::kHold) goal_mode_ = cmd.arm_mode;
  if (goal_mode_ == ArmMode::kHold) return out;

  // one tick's travel towards the goal, from the previous target of a continuing stream or from the
  // measurement
  const double limit = max_step_ + kStepSlack;
  const bool continuing = sent_mode_ == goal_mode_;
  bool limited = false;
  out.arm_mode = goal_mode_;
  if (goal_mode_ == ArmMode::kServoJoints) {
    const std::array<double, kArmJoints>& from = continuing ? sent_joints_ : obs.joint_positions;
    for (int j = 0; j < kArmJoints; ++j) {
      out.joint_targets[j] = std::clamp(goal_joints_[j], from[j] - limit, from[j] + limit);
      limited = limited || out.joint_targets[j] != goal_joints_[j];
    }
    out.tool_rotation = 0.0;
    sent_joints_ = out.joint_targets;
    if (limited) ++stats_.rate_limited_joints;
  } else {
    const double from = continuing ? sent_tool_rotation_ : obs.tool_rotation;
    out.tool_rotation = std::clamp(goal_tool_rotation_, from - limit, from + limit);
    out.joint_targets = {};
    limited = out.tool_rotation != goal_tool_rotation_;
    sent_tool_rotation_ = out.tool_rotation;
    if (limited) ++stats_.rate_limited_tool_rotations;
  }
  sent_mode_ = goal_mode_;
  if (!limited) goal_mode_ = ArmMode::kHold;  // reached: later Holds keep it
  return out;
}

}  // namespace slip

#pragma once
// The last step before a command reaches the robot: a non-finite, out-of-limit or too fast command
// never does.

#include <array>
#include <cstdint>

#include "engine/core/command.h"
#include "engine/core/controller.h"
#include "engine/core/observation.h"

namespace slip {

struct SafetyFilterStats {
  std::int64_t rejected_non_finite = 0;   ///< commands replaced by Hold (NaN/inf in a used field)
  std::int64_t clamped_joints = 0;        ///< joint targets clamped into the limits
  std::int64_t rate_limited_joints = 0;   ///< joint targets shortened to one tick's travel
  std::int64_t rate_limited_tool_rotations = 0;  ///< tool-rotation targets shortened to one tick's turn
};

class SafetyFilter {
 public:
  /// Each tick's step is limited to joint_speed_limit / tick_rate_hz (joints and tool rotation).
  explicit SafetyFilter(const RobotDescription& robot);
  /// Returns the command to send this tick, given the latest observation. An arm command becomes the
  /// goal (joint targets clamped to the limits, tool rotation to +-pi); what is sent moves towards it
  /// by at most one tick's travel (joint_speed_limit / tick_rate_hz per joint, and about the grasp
  /// axis), from the previous target sent when that was in the same mode, else from the measured
  /// joint positions (tool rotation). A goal one tick cannot reach is approached over the following
  /// ticks, through Holds (Hold means "keep the latest target", which is the goal), until reached or
  /// replaced. A non-finite target or measurement gives Hold and drops the goal. The gripper part of
  /// the command always passes unchanged.
  Command Apply(const Command& cmd, const Observation& obs) noexcept;
  const SafetyFilterStats& stats() const { return stats_; }
  /// [rad] the largest step one tick may make, per joint and about the grasp axis.
  double max_step() const { return max_step_; }

 private:
  RobotDescription robot_;
  double max_step_ = 0.0;                           // [rad] per tick
  ArmMode goal_mode_ = ArmMode::kHold;              // kHold: no goal left to approach
  std::array<double, kArmJoints> goal_joints_{};    // [rad]
  double goal_tool_rotation_ = 0.0;                 // [rad]
  ArmMode sent_mode_ = ArmMode::kHold;              // of the last arm motion sent
  std::array<double, kArmJoints> sent_joints_{};    // [rad] its joint targets
  double sent_tool_rotation_ = 0.0;                 // [rad] its tool rotation
  SafetyFilterStats stats_;
};

}  // namespace slip

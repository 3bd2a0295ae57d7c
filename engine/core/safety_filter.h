#pragma once
// The last step before a command reaches the robot: a non-finite or out-of-limit command never does.

#include "engine/core/command.h"
#include "engine/core/controller.h"

namespace slip {

struct SafetyFilterStats {
  int rejected_non_finite = 0;   ///< commands replaced by Hold (NaN/inf in a used field)
  int clamped_joints = 0;        ///< joint targets clamped into the limits
};

class SafetyFilter {
 public:
  explicit SafetyFilter(const RobotDescription& robot) : robot_(robot) {}
  /// Returns the command to send: Hold for a non-finite arm target (the gripper part is kept),
  /// joint targets clamped to the joint limits, tool rotation clamped to +-pi.
  Command Apply(const Command& cmd) noexcept;
  const SafetyFilterStats& stats() const { return stats_; }

 private:
  RobotDescription robot_;
  SafetyFilterStats stats_;
};

}  // namespace slip

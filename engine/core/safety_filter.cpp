#include "engine/core/safety_filter.h"

#include <algorithm>
#include <cmath>

namespace slip {

Command SafetyFilter::Apply(const Command& cmd) noexcept {
  Command out = cmd;
  // non-finite arm targets: hold the arm, keep the gripper request
  bool finite = std::isfinite(cmd.tool_rotation);
  for (double q : cmd.joint_targets) finite = finite && std::isfinite(q);
  if (!finite && cmd.arm_mode != ArmMode::kHold) {
    ++stats_.rejected_non_finite;
    out.arm_mode = ArmMode::kHold;
    out.joint_targets = {};
    out.tool_rotation = 0.0;
    return out;
  }
  if (cmd.arm_mode == ArmMode::kServoJoints) {
    for (int j = 0; j < kArmJoints; ++j) {
      const double q = std::clamp(cmd.joint_targets[j], robot_.joint_lower[j], robot_.joint_upper[j]);
      if (q != cmd.joint_targets[j]) ++stats_.clamped_joints;
      out.joint_targets[j] = q;
    }
  }
  if (cmd.arm_mode == ArmMode::kToolRotation) out.tool_rotation = std::clamp(cmd.tool_rotation, -M_PI, M_PI);
  return out;
}

}  // namespace slip

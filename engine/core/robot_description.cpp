#include "engine/core/robot_description.h"

#include <algorithm>
#include <limits>

namespace slip {

void SetArmJointLimits(RobotDescription& d, const std::array<ArmJointLimits, kArmJoints>& joints) {
  double speed = std::numeric_limits<double>::infinity();
  for (int j = 0; j < kArmJoints; ++j) {
    d.joint_lower[j] = joints[j].lower;
    d.joint_upper[j] = joints[j].upper;
    if (joints[j].velocity > 0.0) speed = std::min(speed, joints[j].velocity);
  }
  if (speed < std::numeric_limits<double>::infinity()) d.joint_speed_limit = speed;
}

}  // namespace slip

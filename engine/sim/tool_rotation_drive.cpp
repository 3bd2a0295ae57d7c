#include "engine/sim/tool_rotation_drive.h"

namespace slip {

JointArray ArmJoints(const SlipRig& rig) noexcept {
  JointArray q{};
  const std::vector<double>& joints = rig.arm_joints();
  for (int j = 0; j < kArmJoints; ++j) q[j] = joints[j];
  return q;
}

ToolRotationDrive::ToolRotationDrive(SlipRig& rig) : rig_(rig), servo_(rig.description(), rig.kinematics()) {
  servo_.Reset(rig_.X_base_tool_start(), ArmJoints(rig_));
}

void ToolRotationDrive::CommandJointTargets(const JointArray& q) noexcept {
  servo_.Deactivate();
  rig_.CommandJointTargets(q);
}

StepStatus ToolRotationDrive::Step() {
  JointArray target;
  if (servo_.active() && rig_.ArmCycleDue() && servo_.Update(ArmJoints(rig_), target)) rig_.CommandJointTargets(target);
  return rig_.Step();
}

}  // namespace slip

#pragma once
// A slip rig stepped with the robot-side tool rotation servo in front of its arm: at each UR control
// cycle the servo turns the latest tool rotation command into the joint target the rig takes. What
// SimRobot does for ArmMode::kToolRotation, for code that drives the rig directly (the grasp
// procedure's slope, tests, benchmarks).

#include "engine/core/tool_rotation_servo.h"
#include "engine/sim/slip_rig.h"

namespace slip {

class ToolRotationDrive {
 public:
  /// The servo starts at the rig's start tool pose and current joints, inactive (the arm holds).
  explicit ToolRotationDrive(SlipRig& rig);

  /// Turns the tool about the grasp axis to `angle` [rad] from the start pose, at the slope rate.
  void Command(double angle) noexcept { servo_.SetTarget(angle); }
  /// servoj to `q` [rad] instead (the rotation reached so far is kept for a later Command).
  void CommandJointTargets(const JointArray& q) noexcept;
  /// One physics step; at a UR control cycle the servo's next joint target first.
  StepStatus Step();

  const ToolRotationServo& servo() const noexcept { return servo_; }
  SlipRig& rig() noexcept { return rig_; }

 private:
  SlipRig& rig_;
  ToolRotationServo servo_;
};

/// The rig's current joints [rad] (RTDE order).
JointArray ArmJoints(const SlipRig& rig) noexcept;

}  // namespace slip

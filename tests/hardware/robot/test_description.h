#pragma once
// The description HardwareRobot's tests run with: the scripted robot's UR5-like limits at 100 Hz, the
// grasp frame 0.15 m out along tool0's z with its x axis (the grasp axis) on tool0's z, so wrist 3
// alone turns the tool about the grasp axis.

#include <Eigen/Geometry>

#include "engine/core/robot_description.h"
#include "tests/support/scripted_robot.h"

namespace slip::testing_support {

inline RobotDescription HardwareTestDescription() {
  RobotDescription d = ScriptedRobotDescription(100.0);
  d.X_tool_grasp = Eigen::Isometry3d::Identity();
  d.X_tool_grasp.translation() = Eigen::Vector3d(0.0, 0.0, 0.15);
  d.X_tool_grasp.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return d;
}

}  // namespace slip::testing_support

#pragma once
// Putting models together: a gripper mounted on an arm's flange becomes one RobotModel (one
// btMultiBody), as on the real robot.

#include <memory>
#include <string>

#include "engine/sim/robot_model.h"

namespace slip {

/// Returns `parent` with `child`'s root link fixed to `parent_link` at X_PC (child root in the
/// parent link frame). Link and joint names must not clash; throws ConfigError otherwise.
std::shared_ptr<const RobotModel> AttachModel(const RobotModel& parent, const std::string& parent_link,
                                              const RobotModel& child,
                                              const Eigen::Isometry3d& X_PC = Eigen::Isometry3d::Identity());

}  // namespace slip

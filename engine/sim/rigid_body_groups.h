#pragma once
// Links welded by fixed joints form one rigid body. This groups them and combines their mass
// properties; the multibody and rigid-body builders consume the groups. No Bullet here.

#include <Eigen/Geometry>
#include <vector>

#include "engine/sim/robot_model.h"

namespace slip {

struct BodyGroup {
  int root_link = 0;                         // the group's top link (frame R)
  int parent_joint = -1;                     // movable joint into this group; -1 for the base
  int parent_group = -1;
  std::vector<int> links;                    // member links, root_link first
  std::vector<Eigen::Isometry3d> X_RL;       // member link frames in R (same order as links)
  double mass = 0.0;                         // [kg]
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();  // principal inertia frame C (origin = COM) in R
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // about C's axes [kg m^2]
};

/// Groups in tree order: group 0 holds the model root; each movable joint starts a group.
std::vector<BodyGroup> GroupRigidBodies(const RobotModel& model);

/// Index of the group holding `link`, and the link's pose in that group's root frame.
struct LinkInGroup {
  int group = -1;
  Eigen::Isometry3d X_RL = Eigen::Isometry3d::Identity();
};
LinkInGroup FindLinkInGroups(const std::vector<BodyGroup>& groups, int link);

}  // namespace slip

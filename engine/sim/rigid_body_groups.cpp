#include "engine/sim/rigid_body_groups.h"

#include <Eigen/Eigenvalues>

namespace slip {
namespace {

// adds `link` and everything fixed below it to the group
void CollectFixed(const RobotModel& model, int link, const Eigen::Isometry3d& X_RL, BodyGroup& group) {
  group.links.push_back(link);
  group.X_RL.push_back(X_RL);
  for (const JointModel& j : model.joints)
    if (j.parent == link && !j.movable()) CollectFixed(model, j.child, X_RL * j.X_PJ, group);
}

void CombineMassProperties(const RobotModel& model, BodyGroup& group) {
  // total mass and COM in R
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < group.links.size(); ++k) {
    const auto& in = model.links[group.links[k]].inertial;
    if (!in) continue;
    mass += in->mass;
    com += in->mass * (group.X_RL[k] * in->X_LI).translation();
  }
  group.mass = mass;
  if (mass <= 0.0) return;
  com /= mass;
  // inertia about the COM in R axes (rotate, then parallel-axis shift)
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < group.links.size(); ++k) {
    const auto& in = model.links[group.links[k]].inertial;
    if (!in) continue;
    const Eigen::Isometry3d X_RI = group.X_RL[k] * in->X_LI;
    const Eigen::Matrix3d R = X_RI.linear();
    const Eigen::Vector3d r = X_RI.translation() - com;
    I += R * in->I_I * R.transpose() + in->mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  // principal axes (right-handed)
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (I + I.transpose()));
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  // keep the link's own axes when the inertia is already diagonal in them
  if ((I - Eigen::Matrix3d(I.diagonal().asDiagonal())).norm() <= 1e-12 * I.norm()) {
    axes.setIdentity();
    group.principal_inertia = I.diagonal();
  } else {
    group.principal_inertia = eig.eigenvalues();
  }
  group.X_RC.linear() = axes;
  group.X_RC.translation() = com;
}

}  // namespace

std::vector<BodyGroup> GroupRigidBodies(const RobotModel& model) {
  std::vector<BodyGroup> groups;
  std::vector<int> group_of_link(model.links.size(), -1);
  auto start_group = [&](int root_link, int parent_joint, int parent_group) {
    BodyGroup g;
    g.root_link = root_link;
    g.parent_joint = parent_joint;
    g.parent_group = parent_group;
    CollectFixed(model, root_link, Eigen::Isometry3d::Identity(), g);
    CombineMassProperties(model, g);
    for (int l : g.links) group_of_link[l] = static_cast<int>(groups.size());
    groups.push_back(std::move(g));
  };
  start_group(model.root, -1, -1);
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const JointModel& joint = model.joints[j];
    if (!joint.movable()) continue;
    start_group(joint.child, static_cast<int>(j), group_of_link[joint.parent]);
  }
  return groups;
}

LinkInGroup FindLinkInGroups(const std::vector<BodyGroup>& groups, int link) {
  for (size_t g = 0; g < groups.size(); ++g)
    for (size_t k = 0; k < groups[g].links.size(); ++k)
      if (groups[g].links[k] == link) return {static_cast<int>(g), groups[g].X_RL[k]};
  return {};
}

}  // namespace slip

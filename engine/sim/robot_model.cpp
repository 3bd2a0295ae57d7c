#include "engine/sim/robot_model.h"

#include <Eigen/Geometry>

namespace slip {

int RobotModel::FindLink(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

int RobotModel::FindJoint(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

int RobotModel::ParentJointOf(int link) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].child == link) return static_cast<int>(i);
  return -1;
}

std::vector<int> RobotModel::MovableJoints() const {
  std::vector<int> out;
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].movable()) out.push_back(static_cast<int>(i));
  return out;
}

double RobotModel::TotalMass() const {
  double m = 0.0;
  for (const LinkModel& l : links)
    if (l.inertial) m += l.inertial->mass;
  return m;
}

double RobotModel::MovingMass() const {
  double m = TotalMass();
  if (root >= 0 && root < static_cast<int>(links.size()) && links[root].inertial)
    m -= links[root].inertial->mass;
  return m;
}

Eigen::Isometry3d JointMotion(const JointModel& joint, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      X.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      X.translation() = q * joint.axis;
      break;
    case JointType::kFixed:
      break;
  }
  return X;
}

Eigen::Isometry3d RobotModel::LinkPoseInRoot(int link, const std::vector<double>& q) const {
  // walk up to the root, composing parent-to-child transforms
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  int current = link;
  while (current != root) {
    const int j = ParentJointOf(current);
    if (j < 0) break;
    const JointModel& joint = joints[j];
    const double qj = q.empty() ? 0.0 : q[j];
    X = joint.X_PJ * JointMotion(joint, qj) * X;
    current = joint.parent;
  }
  return X;
}

}  // namespace slip

#include "engine/core/grasp_frame.h"

namespace slip {

Eigen::Isometry3d GraspFrameFromPads(const Eigen::Isometry3d& X_pad0, const Eigen::Isometry3d& X_pad1,
                                     const Eigen::Vector3d& up) noexcept {
  const Eigen::Vector3d axis = X_pad1.linear().col(2);
  const Eigen::Vector3d z = (up - up.dot(axis) * axis).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = axis;
  X.linear().col(2) = z;
  X.linear().col(1) = z.cross(axis);
  X.translation() = 0.5 * (X_pad0.translation() + X_pad1.translation());
  return X;
}

double ToolRotationAboutGraspAxis(const Eigen::Matrix3d& R_BT_start, const Eigen::Matrix3d& R_BT,
                                  const Eigen::Isometry3d& X_TG) noexcept {
  const Eigen::Matrix3d R_rel = R_BT_start.transpose() * R_BT;  // in the start tool frame
  const Eigen::AngleAxisd aa(R_rel);
  return aa.angle() * aa.axis().dot(X_TG.linear().col(0));
}

Eigen::Isometry3d ToolPoseTurnedAboutGraspAxis(const Eigen::Isometry3d& X_BT_start, const Eigen::Isometry3d& X_TG,
                                               double angle) noexcept {
  const Eigen::Isometry3d X_BG = X_BT_start * X_TG;
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(angle, X_BG.linear().col(0)).toRotationMatrix();
  turn.translation() = X_BG.translation() - turn.linear() * X_BG.translation();
  return turn * X_BT_start;
}

}  // namespace slip

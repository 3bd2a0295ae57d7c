#pragma once
// Grasp-frame geometry: the frame between the pads, the tool's rotation about the grasp axis and the
// tool pose that turns about it. Frames: X_AB is the pose of frame B in frame A; B = arm base,
// T = tool0, G = grasp frame.

#include <Eigen/Geometry>

namespace slip {

/// The grasp frame from the two pad frames (z = each pad's inward normal) and an up direction, all in
/// one frame: origin at the pads' midpoint, x = pad 1's normal (the grasp axis, from pad 1 to pad 0),
/// z = `up` made perpendicular to x, y = z x x.
Eigen::Isometry3d GraspFrameFromPads(const Eigen::Isometry3d& X_pad0, const Eigen::Isometry3d& X_pad1,
                                     const Eigen::Vector3d& up) noexcept;

/// The tool's rotation about the grasp axis [rad] between two tool0 orientations in the arm base
/// (R_BT_start at the episode start, R_BT now): the rotation vector of R_BT_start^T R_BT projected on
/// the grasp axis (x of X_TG).
double ToolRotationAboutGraspAxis(const Eigen::Matrix3d& R_BT_start, const Eigen::Matrix3d& R_BT,
                                  const Eigen::Isometry3d& X_TG) noexcept;

/// tool0 in the arm base [m] after turning the start pose X_BT_start by `angle` [rad] about the grasp
/// axis through the grasp frame's origin (the pads' midpoint stays where it was).
Eigen::Isometry3d ToolPoseTurnedAboutGraspAxis(const Eigen::Isometry3d& X_BT_start, const Eigen::Isometry3d& X_TG,
                                               double angle) noexcept;

}  // namespace slip

#pragma once
// The gripper's palm and how far an object reaches toward it. An object turning in the hand
// about the grasp axis sweeps the part of it beyond the axis toward the gripper's base; a part
// reaching farther from the axis than the base's face lies behind the pads comes to rest on the
// base (on the real 2F-85 as in the simulation), and the object cannot turn 180 deg.

#include <Eigen/Geometry>
#include <string>

namespace slip {

struct RobotModel;

/// Swing clearance left between an object's far end and the palm when the inferred grasp is
/// placed (object_defaults) [m].
constexpr double kPalmMargin = 0.005;

/// The bundled Robotiq 2F-85 with tactile pads, the slip rig's default gripper (absolute path).
std::string BundledGripperUrdf();

/// The farthest point of `model`'s collision geometry (every link at its zero-joint pose, in the
/// root link's frame) along `direction` (unit): max over the geometry of q . direction [m].
/// Boxes, cylinders and spheres exactly; meshes by their vertices (absent meshes are skipped).
double CollisionSupport(const RobotModel& model, const Eigen::Vector3d& direction);

/// The palm distance of a gripper model with pad_0 and pad_1 frames: from the pads' midpoint back
/// along the approach direction (from the root link's origin toward that midpoint, across the
/// grasp axis) to the farthest point of the root link's collision geometry, its base [m]. Throws
/// ConfigError naming the file when the pads are missing or the base reaches past them.
double GripperPalmDistance(const RobotModel& gripper);

/// GripperPalmDistance of the bundled gripper, loaded once (55 mm: the pads 145 mm in front of
/// the base's origin, the face of its collision box at 90 mm). Thread-safe.
double BundledGripperPalmDistance();

}  // namespace slip

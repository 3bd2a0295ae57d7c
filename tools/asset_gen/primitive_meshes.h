#pragma once
// Cylinders and boxes with rounded edges: the building blocks of the robot link meshes.

#include <Eigen/Geometry>

#include "tools/asset_gen/shaded_mesh.h"

namespace slip::asset_gen {

enum class Axis { kX, kY, kZ };

/// Closed cylinder along z, centred at the origin, with its two rim edges rounded by `fillet` [m]
/// (0 = sharp). segments around the axis, fillet_segments per rounded edge.
ShadedMesh MakeRoundedCylinder(double radius, double length, double fillet, int segments,
                               int fillet_segments = 3);

/// Closed box of full extents `size` [m], centred at the origin, every edge and corner rounded by
/// `fillet` [m] (> 0, at most half the smallest extent), fillet_segments per quarter round.
ShadedMesh MakeRoundedBox(const Eigen::Vector3d& size, double fillet, int fillet_segments = 3);

/// Exact rotation that maps +z onto the given axis (x: Ry(pi/2), y: Rx(-pi/2), z: identity).
Eigen::Matrix3d RotationZTo(Axis axis);

/// URDF roll-pitch-yaw of RotationZTo(axis) [rad].
Eigen::Vector3d RpyZTo(Axis axis);

}  // namespace slip::asset_gen

#pragma once
// Surfaces of revolution about the z axis from an (r, z) profile, closed at both ends.

#include <Eigen/Core>
#include <vector>

#include "tools/asset_gen/shaded_mesh.h"

namespace slip::asset_gen {

struct LatheOptions {
  int segments = 48;          // vertices around the axis [-]
  double phase = 0.0;         // angle of the first vertex column about +z, from +x [rad]
  double radius_scale = 1.0;  // multiplies every r, e.g. 1/cos(pi/segments) to circumscribe [-]
  double crease_angle = 0.8;  // profile corners turning more than this get split normals [rad]
};

/// Revolves a profile of (r, z) points [m] that starts and ends on the axis (r == 0 there, > 0
/// elsewhere) and runs so that the solid lies toward the axis, e.g. bottom cap centre, rim, side,
/// top rim, top cap centre. The result is closed and triangles are counter-clockwise from outside.
/// Throws std::invalid_argument on a malformed profile.
ShadedMesh MakeLathe(const std::vector<Eigen::Vector2d>& profile, const LatheOptions& options);

/// Replaces each interior corner i of a polyline with a circular arc of radius fillets[i] [m]
/// tangent to both neighbouring segments (arc_segments pieces); fillet 0 keeps the sharp corner.
/// fillets has one entry per point; the end points are never rounded.
/// Throws std::invalid_argument when two fillets would overlap on one segment.
std::vector<Eigen::Vector2d> RoundCorners(const std::vector<Eigen::Vector2d>& corners,
                                          const std::vector<double>& fillets, int arc_segments);

}  // namespace slip::asset_gen

#pragma once
// Closed prisms: a convex section in the x-y plane extruded along z (for objects whose contact
// faces are curved but that are narrower than a cylinder of that curvature).

#include <Eigen/Core>
#include <vector>

#include "tools/asset_gen/shaded_mesh.h"

namespace slip::asset_gen {

/// The section is a convex polygon, counter-clockwise seen from +z [m]; the prism runs from z0
/// to z1 [m]. Side normals are smooth (averaged over the two edges at each section vertex),
/// cap normals flat.
ShadedMesh MakeExtrusion(const std::vector<Eigen::Vector2d>& section, double z0, double z1);

/// A section bounded by two circular arcs of radius `arc_radius` [m] facing +-x, `half_width` [m]
/// from the centre at y = 0, cut flat at y = +-half_depth [m]; `arc_points` per arc (odd, so a
/// vertex lies exactly at x = +-half_width).
std::vector<Eigen::Vector2d> TwoArcSection(double arc_radius, double half_width, double half_depth, int arc_points);

}  // namespace slip::asset_gen

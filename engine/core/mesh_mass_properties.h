#pragma once
// Volume, centre of mass and inertia of a closed triangle mesh of uniform density.

#include <Eigen/Core>

#include "engine/core/triangle_mesh.h"

namespace slip {

/// Mass properties of the solid a closed triangle mesh bounds, for density 1.
struct MeshMassProperties {
  double volume = 0.0;                            // [m^3], signed (< 0: inward triangles)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // centre of mass, mesh frame [m]
  Eigen::Matrix3d inertia_per_density = Eigen::Matrix3d::Zero();  // about com, mesh axes [m^5]
};

/// Exact for closed meshes (divergence theorem over signed tetrahedra). Triangles must be
/// counter-clockwise seen from outside; vertex welding is not needed, only geometric closure.
/// Inertia of a body of mass m: inertia_per_density * m / volume [kg m^2].
/// An empty mesh or one of zero volume gives all zeros.
MeshMassProperties ComputeMassProperties(const TriangleMesh& mesh);

}  // namespace slip

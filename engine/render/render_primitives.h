#pragma once
// Render meshes of the URDF primitives and of plain triangle meshes (flat arrays, outward normals).

#include <Eigen/Core>
#include <vector>

#include "engine/core/triangle_mesh.h"
#include "engine/render/render_scene.h"

namespace slip {

/// A box centred on the origin with full extents `size` [m]; flat faces (24 vertices).
RenderMesh BoxRenderMesh(const Eigen::Vector3d& size);
/// A cylinder along z centred on the origin, smooth side, flat caps.
RenderMesh CylinderRenderMesh(double radius, double length, int segments = 32);
/// A UV sphere centred on the origin.
RenderMesh SphereRenderMesh(double radius, int segments = 24, int rings = 12);
/// A triangle mesh with per-vertex normals (empty: flat normals, each triangle its own vertices).
RenderMesh TriangleRenderMesh(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& normals);

}  // namespace slip

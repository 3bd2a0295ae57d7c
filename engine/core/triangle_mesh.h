#pragma once
// A plain indexed triangle mesh (no I/O): shared by the mesh loader, asset generators and renderer.

#include <Eigen/Core>
#include <vector>

namespace slip {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // [m]
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise seen from outside
};

}  // namespace slip

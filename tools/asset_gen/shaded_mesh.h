#pragma once
// A triangle mesh with one unit normal per vertex, the form the visual OBJ files are written in.

#include <Eigen/Geometry>
#include <vector>

#include "engine/core/triangle_mesh.h"

namespace slip::asset_gen {

struct ShadedMesh {
  TriangleMesh mesh;                     // [m]
  std::vector<Eigen::Vector3d> normals;  // one per vertex, unit, outward
};

/// Appends src, posed by X_DS (pose of src's frame in dst's frame), to dst.
void AppendMesh(ShadedMesh& dst, const ShadedMesh& src,
                const Eigen::Isometry3d& X_DS = Eigen::Isometry3d::Identity());

/// A pose from a translation [m] and URDF roll-pitch-yaw [rad] (R = Rz(y) Ry(p) Rx(r)).
Eigen::Isometry3d PoseXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

}  // namespace slip::asset_gen

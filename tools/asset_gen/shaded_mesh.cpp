#include "tools/asset_gen/shaded_mesh.h"

namespace slip::asset_gen {

void AppendMesh(ShadedMesh& dst, const ShadedMesh& src, const Eigen::Isometry3d& X_DS) {
  const int offset = static_cast<int>(dst.mesh.vertices.size());
  for (const Eigen::Vector3d& v : src.mesh.vertices) dst.mesh.vertices.push_back(X_DS * v);
  for (const Eigen::Vector3d& n : src.normals) dst.normals.push_back(X_DS.linear() * n);
  for (const Eigen::Vector3i& t : src.mesh.triangles) {
    dst.mesh.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  }
}

Eigen::Isometry3d PoseXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

}  // namespace slip::asset_gen

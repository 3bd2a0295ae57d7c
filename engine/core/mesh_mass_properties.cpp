#include "engine/core/mesh_mass_properties.h"

#include <Eigen/Geometry>

namespace slip {

MeshMassProperties ComputeMassProperties(const TriangleMesh& mesh) {
  MeshMassProperties out;
  if (mesh.vertices.empty() || mesh.triangles.empty()) return out;

  // integrate about the vertex mean to keep round-off small for meshes far from the origin
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices) ref += v;
  ref /= static_cast<double>(mesh.vertices.size());

  // each triangle spans a signed tetrahedron with ref: sum volume, first and second moments
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // integral of x dV [m^4]
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T dV [m^5]
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - ref;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - ref;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - ref;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second += (v / 20.0) *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (volume == 0.0) return out;

  // shift the second moment to the centre of mass, then inertia = tr(C) 1 - C
  const Eigen::Vector3d com_rel = first / volume;
  const Eigen::Matrix3d c_com = second - volume * com_rel * com_rel.transpose();
  out.volume = volume;
  out.com = ref + com_rel;
  out.inertia_per_density = c_com.trace() * Eigen::Matrix3d::Identity() - c_com;
  return out;
}

}  // namespace slip

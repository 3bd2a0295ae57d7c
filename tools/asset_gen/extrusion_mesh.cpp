#include "tools/asset_gen/extrusion_mesh.h"

#include <cmath>
#include <stdexcept>

namespace slip::asset_gen {

ShadedMesh MakeExtrusion(const std::vector<Eigen::Vector2d>& section, double z0, double z1) {
  const int n = static_cast<int>(section.size());
  if (n < 3 || !(z1 > z0)) throw std::invalid_argument("MakeExtrusion: need >= 3 points and z1 > z0");
  ShadedMesh out;
  // sides: one ring at each end, smooth normals
  for (double z : {z0, z1}) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d prev = section[(i + n - 1) % n], next = section[(i + 1) % n];
      const Eigen::Vector2d e1 = section[i] - prev, e2 = next - section[i];
      const Eigen::Vector2d normal = (Eigen::Vector2d(e1.y(), -e1.x()).normalized() +
                                      Eigen::Vector2d(e2.y(), -e2.x()).normalized()).normalized();
      out.mesh.vertices.emplace_back(section[i].x(), section[i].y(), z);
      out.normals.emplace_back(normal.x(), normal.y(), 0.0);
    }
  }
  for (int i = 0; i < n; ++i) {
    const int a = i, b = (i + 1) % n, c = n + (i + 1) % n, d = n + i;
    out.mesh.triangles.emplace_back(a, b, c);
    out.mesh.triangles.emplace_back(a, c, d);
  }
  // caps: fans with flat normals
  for (int end = 0; end < 2; ++end) {
    const double z = end == 0 ? z0 : z1;
    const int base = static_cast<int>(out.mesh.vertices.size());
    for (int i = 0; i < n; ++i) {
      out.mesh.vertices.emplace_back(section[i].x(), section[i].y(), z);
      out.normals.emplace_back(0.0, 0.0, end == 0 ? -1.0 : 1.0);
    }
    for (int i = 1; i + 1 < n; ++i) {
      if (end == 0) out.mesh.triangles.emplace_back(base, base + i + 1, base + i);
      else out.mesh.triangles.emplace_back(base, base + i, base + i + 1);
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> TwoArcSection(double arc_radius, double half_width, double half_depth, int arc_points) {
  if (arc_points < 3 || arc_points % 2 == 0 || !(half_depth < arc_radius) || !(half_width > 0.0))
    throw std::invalid_argument("TwoArcSection: odd arc_points >= 3 and half_depth < arc_radius");
  const double centre = half_width - arc_radius;  // the +x arc's centre on the x axis [m]
  std::vector<Eigen::Vector2d> out;
  // the +x arc from y = -half_depth to +half_depth, then the -x arc back: counter-clockwise
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    for (int i = 0; i < arc_points; ++i) {
      const double y = s * half_depth * (-1.0 + 2.0 * i / (arc_points - 1));
      const double x = s * (centre + std::sqrt(arc_radius * arc_radius - y * y));
      out.emplace_back(x, y);
    }
  }
  return out;
}

}  // namespace slip::asset_gen

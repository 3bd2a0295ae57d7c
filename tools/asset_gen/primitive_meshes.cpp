#include "tools/asset_gen/primitive_meshes.h"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

#include "tools/asset_gen/lathe_mesh.h"

namespace slip::asset_gen {
namespace {

constexpr double kPi = 3.14159265358979323846;

// grid coordinates along one box axis: sampled so that the fillet arc is uniform in angle
std::vector<double> AxisGrid(double half, double fillet, int fillet_segments) {
  const double inner = half - fillet;
  std::vector<double> positive;
  for (int k = 0; k <= fillet_segments; ++k) {
    positive.push_back(inner + fillet * std::tan(0.25 * kPi * k / fillet_segments));
  }
  positive.back() = half;
  std::vector<double> grid;
  for (auto it = positive.rbegin(); it != positive.rend(); ++it) grid.push_back(-*it);
  if (inner > 0.0) {
    grid.insert(grid.end(), positive.begin(), positive.end());
  } else {
    grid.insert(grid.end(), positive.begin() + 1, positive.end());
  }
  return grid;
}

}  // namespace

ShadedMesh MakeRoundedCylinder(double radius, double length, double fillet, int segments,
                               int fillet_segments) {
  const double h = 0.5 * length;
  const std::vector<Eigen::Vector2d> corners = {{0.0, -h}, {radius, -h}, {radius, h}, {0.0, h}};
  LatheOptions options;
  options.segments = segments;
  return MakeLathe(RoundCorners(corners, {0.0, fillet, fillet, 0.0}, fillet_segments), options);
}

ShadedMesh MakeRoundedBox(const Eigen::Vector3d& size, double fillet, int fillet_segments) {
  const Eigen::Vector3d half = 0.5 * size;
  if (!(fillet > 0.0) || fillet > half.minCoeff()) {
    throw std::invalid_argument("rounded box fillet must be in (0, half the smallest extent]");
  }
  std::array<std::vector<double>, 3> grid;
  for (int a = 0; a < 3; ++a) grid[a] = AxisGrid(half[a], fillet, fillet_segments);
  const Eigen::Vector3d inner = half - Eigen::Vector3d::Constant(fillet);

  // each face: normal axis, sign, and in-plane axes (u, v) with u x v = outward normal
  struct Face {
    int normal, u, v;
    double sign;
  };
  const Face faces[6] = {{0, 1, 2, 1.0},  {0, 2, 1, -1.0}, {1, 2, 0, 1.0},
                         {1, 0, 2, -1.0}, {2, 0, 1, 1.0},  {2, 1, 0, -1.0}};

  // points on the box surface map to the rounded surface; shared edges weld by exact coordinates
  ShadedMesh out;
  std::map<std::array<double, 3>, int> index_of;
  auto vertex = [&](const Eigen::Vector3d& s) {
    const std::array<double, 3> key = {s.x(), s.y(), s.z()};
    auto it = index_of.find(key);
    if (it != index_of.end()) return it->second;
    const Eigen::Vector3d c = s.cwiseMax(-inner).cwiseMin(inner);
    const Eigen::Vector3d n = (s - c).normalized();
    const int id = static_cast<int>(out.mesh.vertices.size());
    out.mesh.vertices.push_back(c + fillet * n);
    out.normals.push_back(n);
    index_of.emplace(key, id);
    return id;
  };
  for (const Face& f : faces) {
    const std::vector<double>& gu = grid[f.u];
    const std::vector<double>& gv = grid[f.v];
    auto point = [&](size_t i, size_t j) {
      Eigen::Vector3d s;
      s[f.normal] = f.sign * half[f.normal];
      s[f.u] = gu[i];
      s[f.v] = gv[j];
      return vertex(s);
    };
    for (size_t i = 0; i + 1 < gu.size(); ++i) {
      for (size_t j = 0; j + 1 < gv.size(); ++j) {
        const int a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                  d = point(i, j + 1);
        out.mesh.triangles.emplace_back(a, b, c);
        out.mesh.triangles.emplace_back(a, c, d);
      }
    }
  }
  return out;
}

Eigen::Matrix3d RotationZTo(Axis axis) {
  Eigen::Matrix3d r;
  switch (axis) {
    case Axis::kX:
      r << 0, 0, 1, 0, 1, 0, -1, 0, 0;
      break;
    case Axis::kY:
      r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
      break;
    case Axis::kZ:
      r.setIdentity();
      break;
  }
  return r;
}

Eigen::Vector3d RpyZTo(Axis axis) {
  switch (axis) {
    case Axis::kX:
      return Eigen::Vector3d(0.0, 0.5 * kPi, 0.0);
    case Axis::kY:
      return Eigen::Vector3d(-0.5 * kPi, 0.0, 0.0);
    case Axis::kZ:
      break;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace slip::asset_gen

#include "engine/core/convex_polyhedron.h"

#include <Eigen/Geometry>

#include <limits>
#include <utility>

namespace slip {
namespace {

// q (on face f's plane) lies inside the face: on the inner side of each of its counter-clockwise edges
bool InsideFace(const ConvexPolyhedron& poly, int f, const Eigen::Vector3d& n, const Eigen::Vector3d& q) {
  const int begin = poly.loop_start[static_cast<size_t>(f)], end = poly.loop_start[static_cast<size_t>(f) + 1];
  for (int k = begin; k < end; ++k) {
    const Eigen::Vector3d& a = poly.vertices[static_cast<size_t>(poly.loop[static_cast<size_t>(k)])];
    const Eigen::Vector3d& b =
        poly.vertices[static_cast<size_t>(poly.loop[static_cast<size_t>(k + 1 < end ? k + 1 : begin)])];
    if (n.dot((b - a).cross(q - a)) < 0.0) return false;
  }
  return true;
}

// the point of segment ab nearest to p
Eigen::Vector3d NearestOnSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return a;
  const double t = std::min(1.0, std::max(0.0, ab.dot(p - a) / length2));
  return a + t * ab;
}

}  // namespace

ConvexPolyhedron MakeConvexPolyhedron(std::vector<Eigen::Vector3d> vertices, const std::vector<std::vector<int>>& faces,
                                      const std::vector<Eigen::Vector4d>& planes) {
  ConvexPolyhedron poly;
  poly.vertices = std::move(vertices);
  poly.planes = planes;
  for (size_t f = 0; f < faces.size(); ++f) {
    const std::vector<int>& loop = faces[f];
    // the loop's area vector: along +n when counter-clockwise
    Eigen::Vector3d area = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < loop.size(); ++k)
      area += poly.vertices[static_cast<size_t>(loop[k])].cross(
          poly.vertices[static_cast<size_t>(loop[(k + 1) % loop.size()])]);
    const bool counter_clockwise = area.dot(planes[f].head<3>()) >= 0.0;
    if (counter_clockwise) poly.loop.insert(poly.loop.end(), loop.begin(), loop.end());
    else poly.loop.insert(poly.loop.end(), loop.rbegin(), loop.rend());
    poly.loop_start.push_back(static_cast<int>(poly.loop.size()));
  }
  return poly;
}

ConvexPolyhedron MakeBoxPolyhedron(const Eigen::Vector3d& h) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  const std::vector<std::vector<int>> faces = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                               {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  const std::vector<Eigen::Vector4d> planes = {{-1, 0, 0, -h.x()}, {1, 0, 0, -h.x()}, {0, -1, 0, -h.y()},
                                               {0, 1, 0, -h.y()},  {0, 0, -1, -h.z()}, {0, 0, 1, -h.z()}};
  return MakeConvexPolyhedron(std::move(v), faces, planes);
}

bool NearestPointOnConvexPolyhedron(const ConvexPolyhedron& poly, const Eigen::Vector3d& p,
                                    Eigen::Vector3d* nearest) {
  // the face whose plane p is farthest outside
  int best = -1;
  double best_height = 0.0;  // [m]
  for (int f = 0; f < poly.face_count(); ++f) {
    const Eigen::Vector4d& plane = poly.planes[static_cast<size_t>(f)];
    const double h = plane.head<3>().dot(p) + plane[3];
    if (h > best_height) {
      best_height = h;
      best = f;
    }
  }
  if (best < 0) return false;  // inside or on every face's plane: inside the solid
  // a face p sees whose projection falls inside it holds the nearest point (p - q is a normal of the
  // solid at q); most queries end at the farthest plane
  auto projection_inside = [&](int f, double h, Eigen::Vector3d* q) {
    const Eigen::Vector3d n = poly.planes[static_cast<size_t>(f)].head<3>();
    *q = p - h * n;
    return InsideFace(poly, f, n, *q);
  };
  Eigen::Vector3d q;
  if (projection_inside(best, best_height, &q)) {
    *nearest = q;
    return true;
  }
  // otherwise it lies on an edge (or a vertex) of a face p sees
  double best_distance2 = std::numeric_limits<double>::infinity();
  for (int f = 0; f < poly.face_count(); ++f) {
    const Eigen::Vector4d& plane = poly.planes[static_cast<size_t>(f)];
    const double h = plane.head<3>().dot(p) + plane[3];
    if (h <= 0.0) continue;
    if (f != best && projection_inside(f, h, &q)) {
      *nearest = q;
      return true;
    }
    const int begin = poly.loop_start[static_cast<size_t>(f)], end = poly.loop_start[static_cast<size_t>(f) + 1];
    for (int k = begin; k < end; ++k) {
      const Eigen::Vector3d& a = poly.vertices[static_cast<size_t>(poly.loop[static_cast<size_t>(k)])];
      const Eigen::Vector3d& b =
          poly.vertices[static_cast<size_t>(poly.loop[static_cast<size_t>(k + 1 < end ? k + 1 : begin)])];
      const Eigen::Vector3d e = NearestOnSegment(a, b, p);
      const double d2 = (p - e).squaredNorm();
      if (d2 < best_distance2) {
        best_distance2 = d2;
        *nearest = e;
      }
    }
  }
  return true;
}

}  // namespace slip

#pragma once
// A convex polyhedron by its faces, and the exact nearest point of its solid to a point: the pad
// contacts' distance query (a sphere against an object's hull is the sphere's centre against the hull).
// Units: metres, in the polyhedron's own frame.

#include <Eigen/Core>

#include <vector>

namespace slip {

struct ConvexPolyhedron {
  std::vector<Eigen::Vector3d> vertices;
  /// per face: the outward unit normal n and the offset d, n . x + d = 0 on the face's plane, > 0 outside
  std::vector<Eigen::Vector4d> planes;
  /// face f's vertex loop is loop[loop_start[f] .. loop_start[f + 1]), counter-clockwise about n
  std::vector<int> loop_start{0};
  std::vector<int> loop;

  int face_count() const { return static_cast<int>(planes.size()); }
};

/// Builds a polyhedron from its vertices and its faces (each a loop of vertex indices in either order,
/// with its plane); each loop is put counter-clockwise about its outward normal. The faces must bound a
/// convex solid (a convex hull's faces do).
ConvexPolyhedron MakeConvexPolyhedron(std::vector<Eigen::Vector3d> vertices, const std::vector<std::vector<int>>& faces,
                                      const std::vector<Eigen::Vector4d>& planes);

/// The box of half extents `half` [m] about the origin, axis-aligned.
ConvexPolyhedron MakeBoxPolyhedron(const Eigen::Vector3d& half);

/// The point of the polyhedron's solid nearest to `p`, exact up to rounding: the projection onto a face
/// p sees when it falls inside that face, else the nearest point of the edges of the faces p sees.
/// Returns false, and leaves `nearest` alone, when p is inside the solid or on its surface.
bool NearestPointOnConvexPolyhedron(const ConvexPolyhedron& polyhedron, const Eigen::Vector3d& p,
                                    Eigen::Vector3d* nearest);

}  // namespace slip

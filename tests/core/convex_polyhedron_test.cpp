// The nearest point of a convex polyhedron: the clamp of a cube, and on a 56-sided prism (the shape of the
// tube objects' hulls) the projection's defining inequality (p - x) . (y - x) <= 0 for every vertex y,
// over seeded random points in every kind of region (faces, edges, vertices), whichever way the faces'
// loops are given.

#include "engine/core/convex_polyhedron.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace slip {
namespace {

// a box of half extents h, its faces' loops reversed if `clockwise`
ConvexPolyhedron Box(const Eigen::Vector3d& h, bool clockwise) {
  const ConvexPolyhedron box = MakeBoxPolyhedron(h);
  if (!clockwise) return box;
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < box.face_count(); ++f)
    faces.emplace_back(box.loop.rbegin() + (box.loop.size() - box.loop_start[f + 1]),
                       box.loop.rbegin() + (box.loop.size() - box.loop_start[f]));
  return MakeConvexPolyhedron(box.vertices, faces, box.planes);
}

// a regular n-gon prism about z: circumradius r, length l
ConvexPolyhedron Prism(int n, double r, double l) {
  std::vector<Eigen::Vector3d> v;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    v.emplace_back(r * std::cos(a), r * std::sin(a), -0.5 * l);
    v.emplace_back(r * std::cos(a), r * std::sin(a), 0.5 * l);
  }
  std::vector<std::vector<int>> faces;
  std::vector<Eigen::Vector4d> planes;
  const double apothem = r * std::cos(M_PI / n);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    faces.push_back({2 * k, 2 * k1, 2 * k1 + 1, 2 * k + 1});
    const double a = 2.0 * M_PI * (k + 0.5) / n;
    planes.emplace_back(std::cos(a), std::sin(a), 0.0, -apothem);
  }
  std::vector<int> bottom, top;
  for (int k = 0; k < n; ++k) {
    bottom.push_back(2 * k);
    top.push_back(2 * k + 1);
  }
  faces.push_back(bottom);
  planes.emplace_back(0, 0, -1, -0.5 * l);
  faces.push_back(top);
  planes.emplace_back(0, 0, 1, -0.5 * l);
  return MakeConvexPolyhedron(v, faces, planes);
}

TEST(ConvexPolyhedronTest, TheNearestPointOfABoxIsTheClampWithEitherLoopOrder) {
  const Eigen::Vector3d h(0.02, 0.01, 0.03);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.06, 0.06);
  for (bool clockwise : {false, true}) {
    const ConvexPolyhedron box = Box(h, clockwise);
    int outside = 0, regions[4] = {0, 0, 0, 0};  // the clamp moved 0..3 coordinates
    for (int i = 0; i < 4000; ++i) {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      const Eigen::Vector3d clamp = p.cwiseMax(-h).cwiseMin(h);
      Eigen::Vector3d x(9, 9, 9);
      const bool found = NearestPointOnConvexPolyhedron(box, p, &x);
      const int moved = static_cast<int>((clamp.array() != p.array()).count());
      ++regions[moved];
      if (moved == 0) {
        EXPECT_FALSE(found) << p.transpose();
        EXPECT_EQ(x, Eigen::Vector3d(9, 9, 9));
        continue;
      }
      ++outside;
      ASSERT_TRUE(found) << p.transpose();
      EXPECT_LT((x - clamp).norm(), 1e-15) << p.transpose() << " -> " << x.transpose();
    }
    // faces, edges and vertices all met
    EXPECT_GT(regions[1], 200);
    EXPECT_GT(regions[2], 200);
    EXPECT_GT(regions[3], 200);
    EXPECT_GT(outside, 3000);
  }
}

TEST(ConvexPolyhedronTest, TheNearestPointOfATubeHullMeetsTheProjectionInequality) {
  const ConvexPolyhedron tube = Prism(56, 0.015, 0.11);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radial(0.0, 0.04), angle(0.0, 2.0 * M_PI), axial(-0.08, 0.08);
  int on_edges = 0;
  for (int i = 0; i < 4000; ++i) {
    const double rho = radial(rng), a = angle(rng);
    const Eigen::Vector3d p(rho * std::cos(a), rho * std::sin(a), axial(rng));
    Eigen::Vector3d x;
    bool outside = false;
    for (const Eigen::Vector4d& plane : tube.planes) outside = outside || plane.head<3>().dot(p) + plane[3] > 0.0;
    ASSERT_EQ(NearestPointOnConvexPolyhedron(tube, p, &x), outside) << p.transpose();
    if (!outside) continue;
    // x is in the solid, and no vertex y lies beyond the plane through x normal to p - x
    int planes_through_x = 0;
    for (const Eigen::Vector4d& plane : tube.planes) {
      const double h = plane.head<3>().dot(x) + plane[3];
      EXPECT_LT(h, 1e-15) << p.transpose();
      planes_through_x += std::abs(h) < 1e-15;
    }
    on_edges += planes_through_x >= 2;
    const Eigen::Vector3d d = p - x;
    for (const Eigen::Vector3d& y : tube.vertices) ASSERT_LT(d.dot(y - x), 1e-17) << p.transpose();
  }
  // the edges' regions (between two side faces, and around the caps) were met
  EXPECT_GT(on_edges, 100);
}

}  // namespace
}  // namespace slip

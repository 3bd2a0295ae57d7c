#include "engine/core/mesh_mass_properties.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slip {
namespace {

constexpr double kPi = 3.14159265358979323846;

// unit cube [0,1]^3, triangles counter-clockwise seen from outside
TriangleMesh UnitCube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

// closed cylinder of radius r, length l along z, centred at the origin
TriangleMesh Cylinder(double r, double l, int segments) {
  TriangleMesh m;
  for (int j = 0; j < segments; ++j) {
    const double a = 2.0 * kPi * j / segments;
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), -0.5 * l);
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.5 * l);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -0.5 * l);
  m.vertices.emplace_back(0.0, 0.0, 0.5 * l);
  for (int j = 0; j < segments; ++j) {
    const int a0 = 2 * j, a1 = 2 * j + 1;
    const int b0 = 2 * ((j + 1) % segments), b1 = b0 + 1;
    m.triangles.emplace_back(a0, b0, b1);
    m.triangles.emplace_back(a0, b1, a1);
    m.triangles.emplace_back(bottom, b0, a0);
    m.triangles.emplace_back(bottom + 1, a1, b1);
  }
  return m;
}

TEST(MeshMassPropertiesTest, UnitCube) {
  const MeshMassProperties p = ComputeMassProperties(UnitCube());
  EXPECT_NEAR(p.volume, 1.0, 1e-12);
  EXPECT_TRUE(p.com.isApprox(Eigen::Vector3d(0.5, 0.5, 0.5), 1e-12));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(p.inertia_per_density(i, j), i == j ? 1.0 / 6.0 : 0.0, 1e-12);
    }
  }
}

TEST(MeshMassPropertiesTest, LatheCylinderMatchesSolidCylinder) {
  const double r = 0.03, l = 0.12, density = 1000.0;
  const MeshMassProperties p = ComputeMassProperties(Cylinder(r, l, 256));
  const double m_exact = density * kPi * r * r * l;
  const double m = density * p.volume;
  EXPECT_NEAR(m / m_exact, 1.0, 5e-3);
  const double ixx = m_exact * (3.0 * r * r + l * l) / 12.0;
  const double izz = m_exact * r * r / 2.0;
  const Eigen::Matrix3d inertia = density * p.inertia_per_density;
  EXPECT_NEAR(inertia(0, 0) / ixx, 1.0, 5e-3);
  EXPECT_NEAR(inertia(1, 1) / ixx, 1.0, 5e-3);
  EXPECT_NEAR(inertia(2, 2) / izz, 1.0, 5e-3);
  EXPECT_NEAR(inertia(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(inertia(0, 2), 0.0, 1e-12);
  EXPECT_NEAR(inertia(1, 2), 0.0, 1e-12);
  EXPECT_LT(p.com.norm(), 1e-12);
}

TEST(MeshMassPropertiesTest, TranslationMovesOnlyTheCom) {
  const TriangleMesh mesh = Cylinder(0.02, 0.1, 48);
  TriangleMesh moved = mesh;
  const Eigen::Vector3d shift(0.7, -1.3, 2.1);
  for (Eigen::Vector3d& v : moved.vertices) v += shift;
  const MeshMassProperties a = ComputeMassProperties(mesh);
  const MeshMassProperties b = ComputeMassProperties(moved);
  EXPECT_NEAR(b.volume, a.volume, 1e-12 * a.volume);
  EXPECT_TRUE((b.com - a.com - shift).norm() < 1e-12);
  EXPECT_TRUE((b.inertia_per_density - a.inertia_per_density).norm() <
              1e-9 * a.inertia_per_density.norm());
}

TEST(MeshMassPropertiesTest, InvertedTrianglesGiveNegativeVolume) {
  TriangleMesh m = UnitCube();
  for (Eigen::Vector3i& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(ComputeMassProperties(m).volume, -1.0, 1e-12);
}

TEST(MeshMassPropertiesTest, EmptyMeshGivesZeros) {
  const MeshMassProperties p = ComputeMassProperties(TriangleMesh{});
  EXPECT_EQ(p.volume, 0.0);
  EXPECT_EQ(p.com, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace slip

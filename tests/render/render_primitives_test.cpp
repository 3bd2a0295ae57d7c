#include "engine/render/render_primitives.h"

#include <gtest/gtest.h>

namespace slip {
namespace {

Eigen::Vector3d Vertex(const RenderMesh& m, size_t i) {
  return Eigen::Vector3d(m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]);
}
Eigen::Vector3d Normal(const RenderMesh& m, size_t i) {
  return Eigen::Vector3d(m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]);
}

// every triangle winds counter-clockwise seen from outside (its face normal points away from the
// centre and agrees with the vertex normals); normals are unit
void ExpectClosedOutward(const RenderMesh& m) {
  ASSERT_EQ(m.positions.size(), m.normals.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (size_t i = 0; i < m.vertex_count(); ++i) EXPECT_NEAR(Normal(m, i).norm(), 1.0, 1e-6);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1], c = m.indices[3 * t + 2];
    const Eigen::Vector3d n = (Vertex(m, b) - Vertex(m, a)).cross(Vertex(m, c) - Vertex(m, a));
    if (n.norm() < 1e-12) continue;  // the sphere's poles
    const Eigen::Vector3d centroid = (Vertex(m, a) + Vertex(m, b) + Vertex(m, c)) / 3.0;
    EXPECT_GT(n.dot(centroid), 0.0) << m.name << " triangle " << t;
    EXPECT_GT(n.dot(Normal(m, a) + Normal(m, b) + Normal(m, c)), 0.0) << m.name << " triangle " << t;
  }
}

TEST(RenderPrimitives, BoxHasSixFlatFacesOfTheRightSize) {
  const RenderMesh m = BoxRenderMesh(Eigen::Vector3d(0.2, 0.4, 0.6));
  EXPECT_EQ(m.vertex_count(), 24u);
  EXPECT_EQ(m.triangle_count(), 12u);
  for (size_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_TRUE(Vertex(m, i).cwiseAbs().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-6));
  ExpectClosedOutward(m);
}

TEST(RenderPrimitives, CylinderAndSphereLieOnTheirSurfaces) {
  const RenderMesh c = CylinderRenderMesh(0.05, 0.2, 16);
  for (size_t i = 0; i < c.vertex_count(); ++i) {
    const Eigen::Vector3d p = Vertex(c, i);
    EXPECT_LE(p.head<2>().norm(), 0.05 + 1e-6);
    EXPECT_NEAR(std::abs(p.z()), 0.1, 1e-6);
  }
  ExpectClosedOutward(c);
  const RenderMesh s = SphereRenderMesh(0.3, 12, 6);
  for (size_t i = 0; i < s.vertex_count(); ++i) EXPECT_NEAR(Vertex(s, i).norm(), 0.3, 1e-6);
  ExpectClosedOutward(s);
}

TEST(RenderPrimitives, TriangleMeshKeepsNormalsOrMakesFlatOnes) {
  TriangleMesh t;
  t.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  t.triangles = {{0, 1, 2}};
  const RenderMesh flat = TriangleRenderMesh(t, {});
  ASSERT_EQ(flat.vertex_count(), 3u);
  EXPECT_TRUE(Normal(flat, 0).isApprox(Eigen::Vector3d::UnitZ()));
  const RenderMesh given = TriangleRenderMesh(t, {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}});
  EXPECT_TRUE(Normal(given, 2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_EQ(given.indices, (std::vector<uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace slip

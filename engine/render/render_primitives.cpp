#include "engine/render/render_primitives.h"

#include <cmath>

namespace slip {
namespace {

uint32_t AddVertex(RenderMesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  for (int k = 0; k < 3; ++k) {
    m.positions.push_back(static_cast<float>(p[k]));
    m.normals.push_back(static_cast<float>(n[k]));
  }
  return static_cast<uint32_t>(m.vertex_count() - 1);
}

void AddTriangle(RenderMesh& m, uint32_t a, uint32_t b, uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

}  // namespace

RenderMesh BoxRenderMesh(const Eigen::Vector3d& size) {
  // per face: normal n along axis a, corners spanned by the other two axes (counter-clockwise)
  RenderMesh m;
  m.name = "box";
  const Eigen::Vector3d h = 0.5 * size;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      uint32_t idx[4];
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int c = 0; c < 4; ++c) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[u] = su[c] * h[u];
        p[v] = sign * sv[c] * h[v];
        idx[c] = AddVertex(m, p, n);
      }
      AddTriangle(m, idx[0], idx[1], idx[2]);
      AddTriangle(m, idx[0], idx[2], idx[3]);
    }
  return m;
}

RenderMesh CylinderRenderMesh(double radius, double length, int segments) {
  RenderMesh m;
  m.name = "cylinder";
  const double hz = 0.5 * length;
  // side: a ring of vertex pairs with radial normals
  for (int i = 0; i <= segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    const Eigen::Vector3d n(std::cos(a), std::sin(a), 0.0);
    AddVertex(m, radius * n + Eigen::Vector3d(0, 0, -hz), n);
    AddVertex(m, radius * n + Eigen::Vector3d(0, 0, hz), n);
  }
  for (int i = 0; i < segments; ++i) {
    const uint32_t b = static_cast<uint32_t>(2 * i);
    AddTriangle(m, b, b + 2, b + 3);
    AddTriangle(m, b, b + 3, b + 1);
  }
  // caps: fans around their centres
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector3d n(0, 0, sign);
    const uint32_t centre = AddVertex(m, Eigen::Vector3d(0, 0, sign * hz), n);
    const uint32_t first = static_cast<uint32_t>(m.vertex_count());
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * M_PI * i / segments;
      AddVertex(m, Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), sign * hz), n);
    }
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = first + static_cast<uint32_t>(i), b = first + static_cast<uint32_t>((i + 1) % segments);
      if (sign > 0) AddTriangle(m, centre, a, b);
      else AddTriangle(m, centre, b, a);
    }
  }
  return m;
}

RenderMesh SphereRenderMesh(double radius, int segments, int rings) {
  RenderMesh m;
  m.name = "sphere";
  for (int r = 0; r <= rings; ++r) {
    const double polar = M_PI * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double az = 2.0 * M_PI * s / segments;
      const Eigen::Vector3d n(std::sin(polar) * std::cos(az), std::sin(polar) * std::sin(az), std::cos(polar));
      AddVertex(m, radius * n, n);
    }
  }
  const uint32_t row = static_cast<uint32_t>(segments + 1);
  for (uint32_t r = 0; r < static_cast<uint32_t>(rings); ++r)
    for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
      const uint32_t a = r * row + s, b = a + row;
      AddTriangle(m, a, b, b + 1);
      AddTriangle(m, a, b + 1, a + 1);
    }
  return m;
}

RenderMesh TriangleRenderMesh(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& normals) {
  RenderMesh m;
  if (normals.size() == mesh.vertices.size()) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) AddVertex(m, mesh.vertices[i], normals[i]);
    for (const Eigen::Vector3i& t : mesh.triangles)
      AddTriangle(m, static_cast<uint32_t>(t[0]), static_cast<uint32_t>(t[1]), static_cast<uint32_t>(t[2]));
    return m;
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    AddTriangle(m, AddVertex(m, a, n), AddVertex(m, b, n), AddVertex(m, c, n));
  }
  return m;
}

}  // namespace slip

#pragma once
// The renderer-neutral scene: meshes uploaded once, then per frame a list of draws (mesh, pose,
// colour) and a view. No OpenGL and no physics types: the world adapter fills it from a World,
// any backend (OpenGL, null) draws it.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace slip {

/// A triangle mesh for drawing, in its own frame, flat arrays ready for a vertex buffer.
struct RenderMesh {
  std::string name;                        // for messages
  std::vector<float> positions;            // x, y, z per vertex [m]
  std::vector<float> normals;              // unit, per vertex (same count as positions)
  std::vector<uint32_t> indices;           // three per triangle, counter-clockwise seen from outside
  size_t vertex_count() const { return positions.size() / 3; }
  size_t triangle_count() const { return indices.size() / 3; }
};

/// One mesh instance in one frame.
struct DrawItem {
  int mesh = -1;                                           // id returned by Renderer::AddMesh
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  // mesh frame in the world
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();         // per axis, applied in the mesh frame [-]
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};            // [0..1]; alpha < 1 is blended after the opaque items
};

/// How to draw a frame besides the items: camera matrices, light, background, floor.
struct RenderView {
  int width = 1280, height = 720;                          // [px]
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();      // world -> camera (OpenGL convention, -z forward)
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();           // camera position in the world [m]
  Eigen::Vector3f light_dir{-0.4f, -0.3f, -1.0f};          // direction the light travels, world frame
  Eigen::Vector3f background_top{0.30f, 0.34f, 0.40f};     // linear RGB [0..1], vertical gradient
  Eigen::Vector3f background_bottom{0.12f, 0.13f, 0.15f};
  bool floor = true;                                       // checkered ground plane z = floor_height
  float floor_height = 0.0f;                               // [m]
  float floor_cell = 0.1f;                                 // checker size [m]
};

}  // namespace slip

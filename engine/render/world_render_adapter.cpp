#include "engine/render/world_render_adapter.h"

#include "engine/render/render_primitives.h"

namespace slip {
namespace {

Eigen::AlignedBox3d MeshBox(const RenderMesh& m) {
  Eigen::AlignedBox3d box;
  for (size_t i = 0; i + 2 < m.positions.size(); i += 3)
    box.extend(Eigen::Vector3d(m.positions[i], m.positions[i + 1], m.positions[i + 2]));
  return box;
}

constexpr int kAllBodies = 1 << 30;

}  // namespace

WorldRenderAdapter::WorldRenderAdapter(const World& world, Renderer& renderer) {
  for (int b = 0; b < world.num_bodies(); ++b) AddVisuals(world.model(b), b, renderer);
}

int WorldRenderAdapter::AddKinematicModel(const RobotModel& model, std::function<Eigen::Isometry3d(int)> link_pose,
                                          Renderer& renderer) {
  kinematic_.push_back(std::move(link_pose));
  const int body = -static_cast<int>(kinematic_.size());
  AddVisuals(model, body, renderer);
  return body;
}

void WorldRenderAdapter::AddVisuals(const RobotModel& model, int body, Renderer& renderer) {
  // unit primitives scaled per visual; file meshes shared by every link that uses the same file and scale
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    for (const Shape& s : model.links[l].visuals) {
      Visual v;
      v.body = body;
      v.link = l;
      v.X_LS = s.X_LS;
      v.rgba = s.rgba.cast<float>();
      const Geometry& g = s.geometry;
      switch (g.type) {
        case GeometryType::kBox:
          if (unit_box_ < 0) unit_box_ = renderer.AddMesh(BoxRenderMesh(Eigen::Vector3d::Ones()));
          v.mesh = unit_box_;
          v.scale = g.box_size;
          v.box = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
          break;
        case GeometryType::kCylinder:
          if (unit_cylinder_ < 0) unit_cylinder_ = renderer.AddMesh(CylinderRenderMesh(1.0, 1.0));
          v.mesh = unit_cylinder_;
          v.scale = Eigen::Vector3d(g.radius, g.radius, g.length);
          v.box = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -0.5), Eigen::Vector3d(1, 1, 0.5));
          break;
        case GeometryType::kSphere:
          if (unit_sphere_ < 0) unit_sphere_ = renderer.AddMesh(SphereRenderMesh(1.0));
          v.mesh = unit_sphere_;
          v.scale = Eigen::Vector3d::Constant(g.radius);
          v.box = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
          break;
        case GeometryType::kMesh: {
          if (!g.mesh) continue;
          const auto key = std::make_pair(g.mesh_file, std::array<double, 3>{g.mesh_scale.x(), g.mesh_scale.y(),
                                                                             g.mesh_scale.z()});
          auto it = file_meshes_.find(key);
          if (it == file_meshes_.end()) {
            RenderMesh m = TriangleRenderMesh(g.mesh->mesh, g.mesh->normals);
            m.name = g.mesh_file;
            it = file_meshes_.emplace(key, std::make_pair(renderer.AddMesh(m), MeshBox(m))).first;
          }
          v.mesh = it->second.first;
          v.box = it->second.second;
          break;
        }
      }
      // scale is applied before X_LS, so the box scales in the shape frame
      v.box = Eigen::AlignedBox3d(v.box.min().cwiseProduct(v.scale), v.box.max().cwiseProduct(v.scale));
      visuals_.push_back(v);
    }
}

Eigen::Isometry3d WorldRenderAdapter::LinkPose(const World& world, int body, int link) const {
  return body >= 0 ? world.LinkPose(body, link) : kinematic_[-1 - body](link);
}

void WorldRenderAdapter::Collect(const World& world, std::vector<DrawItem>& items) const {
  items.clear();
  items.reserve(visuals_.size());
  for (const Visual& v : visuals_) {
    auto hidden = hidden_.find(v.body);
    if (hidden != hidden_.end() && hidden->second) continue;
    DrawItem item;
    item.mesh = v.mesh;
    item.X_WM = LinkPose(world, v.body, v.link) * v.X_LS;
    item.scale = v.scale;
    auto colour = colour_override_.find(v.body);
    item.rgba = colour == colour_override_.end() ? v.rgba : colour->second;
    items.push_back(item);
  }
}

void WorldRenderAdapter::SetBodyColour(int body, std::optional<Eigen::Vector4f> rgba) {
  if (rgba) colour_override_[body] = *rgba;
  else colour_override_.erase(body);
}

void WorldRenderAdapter::SetBodyVisible(int body, bool visible) { hidden_[body] = !visible; }

Eigen::AlignedBox3d WorldRenderAdapter::BodyBounds(const World& world, int body) const {
  Eigen::AlignedBox3d box;
  for (const Visual& v : visuals_) {
    if ((body != kAllBodies && v.body != body) || v.box.isEmpty()) continue;
    const Eigen::Isometry3d X = LinkPose(world, v.body, v.link) * v.X_LS;
    for (int c = 0; c < 8; ++c) box.extend(X * v.box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return box;
}

std::unique_ptr<WorldRenderAdapter> MakeRigRenderAdapter(const SlipRig& rig, Renderer& renderer) {
  auto adapter = std::make_unique<WorldRenderAdapter>(rig.world(), renderer);
  adapter->AddKinematicModel(rig.arm_model(), [&rig](int link) { return rig.ArmLinkPose(link); }, renderer);
  return adapter;
}

Eigen::AlignedBox3d WorldRenderAdapter::SceneBounds(const World& world) const { return BodyBounds(world, kAllBodies); }

}  // namespace slip

#pragma once
// Builds the renderer-neutral scene from a simulated World: one render mesh per distinct visual
// geometry of every body (uploaded once), and per frame the draw items at the links' poses.
// The only render file that sees engine/sim (it links slip_sim; the GL code does not).

#include <Eigen/Geometry>
#include <functional>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/render/renderer.h"
#include "engine/sim/slip_rig.h"
#include "engine/sim/world.h"

namespace slip {

class WorldRenderAdapter {
 public:
  /// Uploads the visuals of every body now in `world` to `renderer`.
  WorldRenderAdapter(const World& world, Renderer& renderer);
  /// Also draws a model that is not a World body (the slip rig's kinematic arm); `link_pose`
  /// gives a link's world pose at every Collect. Returns its body id for the setters below
  /// (negative: -1 for the first such model, -2 for the next).
  int AddKinematicModel(const RobotModel& model, std::function<Eigen::Isometry3d(int link)> link_pose,
                        Renderer& renderer);

  /// This frame's draw items (link poses read from `world`, the same world as at construction).
  void Collect(const World& world, std::vector<DrawItem>& items) const;

  /// Overrides the colour of every visual of a body (nullopt: the URDF's colours again).
  void SetBodyColour(int body, std::optional<Eigen::Vector4f> rgba);
  void SetBodyVisible(int body, bool visible);

  /// World-space box around a body's visuals now [m] (empty box for a body without visuals).
  Eigen::AlignedBox3d BodyBounds(const World& world, int body) const;
  /// The box around everything drawn [m].
  Eigen::AlignedBox3d SceneBounds(const World& world) const;
  int visual_count() const { return static_cast<int>(visuals_.size()); }

 private:
  struct Visual {
    int body = -1, link = -1;
    Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();
    int mesh = -1;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    Eigen::Vector4f rgba = Eigen::Vector4f::Ones();
    Eigen::AlignedBox3d box;            // of the scaled mesh in the shape frame [m]
  };
  void AddVisuals(const RobotModel& model, int body, Renderer& renderer);
  Eigen::Isometry3d LinkPose(const World& world, int body, int link) const;

  std::vector<Visual> visuals_;
  std::vector<std::function<Eigen::Isometry3d(int)>> kinematic_;   // body -1 - k
  int unit_box_ = -1, unit_cylinder_ = -1, unit_sphere_ = -1;
  std::map<std::pair<std::string, std::array<double, 3>>, std::pair<int, Eigen::AlignedBox3d>> file_meshes_;
  std::map<int, Eigen::Vector4f> colour_override_;
  std::map<int, bool> hidden_;
};

/// The paper's rig: its World's bodies (gripper, object) plus the kinematic UR5 (the rig must
/// outlive the adapter).
std::unique_ptr<WorldRenderAdapter> MakeRigRenderAdapter(const SlipRig& rig, Renderer& renderer);

}  // namespace slip

#include "engine/render/rig_camera.h"

#include <cmath>

#include "engine/core/config_error.h"

namespace slip {

std::vector<std::string> RigCameraFramings() { return {"grasp", "side", "overview"}; }

OrbitCamera RigCamera(const SlipRig& rig, const std::string& framing) {
  // the grasp point and axis from the pads (through the tool0 pad frame)
  const World& world = rig.world();
  const RobotModel& gripper = world.model(rig.gripper_body());
  const Eigen::Isometry3d X0 = world.LinkPose(rig.gripper_body(), gripper.FindLink("pad_0"));
  const Eigen::Isometry3d X1 = world.LinkPose(rig.gripper_body(), gripper.FindLink("pad_1"));
  const Eigen::Vector3d centre = 0.5 * (X0.translation() + X1.translation());
  const Eigen::Vector3d axis = (X0.translation() - X1.translation()).normalized();
  const double axis_yaw = std::atan2(axis.y(), axis.x());
  OrbitCamera c;
  c.fov_y = 0.75;
  if (framing == "grasp") {
    c.target = centre;
    c.yaw = axis_yaw + 0.45;
    c.pitch = 0.3;
    c.distance = 0.42;
  } else if (framing == "side") {
    c.target = centre;
    c.yaw = axis_yaw + M_PI / 2;
    c.pitch = 0.2;
    c.distance = 0.45;
  } else if (framing == "overview") {
    c.target = 0.5 * centre + Eigen::Vector3d(0, 0, 0.15);
    c.yaw = axis_yaw + 0.9;
    c.pitch = 0.45;
    c.distance = 1.6;
  } else {
    ThrowConfigError({"camera", 0, "framing", framing}, "unknown", "use grasp, side or overview");
  }
  return c;
}

}  // namespace slip

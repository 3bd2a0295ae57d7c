#include "engine/sim/palm_clearance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/config_error.h"
#include "engine/sim/robot_model.h"
#include "engine/sim/urdf_loader.h"
#include "slip_build_info.h"

namespace slip {
namespace {

// max over one shape (in its link frame L, the link at X_RL) of q . v, v in the root frame
double ShapeSupport(const Shape& s, const Eigen::Isometry3d& X_RL, const Eigen::Vector3d& v) {
  const Eigen::Isometry3d X_RS = X_RL * s.X_LS;
  const Eigen::Vector3d w = X_RS.linear().transpose() * v;  // v in the shape's frame
  const double c = X_RS.translation().dot(v);
  const Geometry& g = s.geometry;
  switch (g.type) {
    case GeometryType::kBox:
      return c + 0.5 * g.box_size.cwiseProduct(w.cwiseAbs()).sum();
    case GeometryType::kCylinder:
      return c + 0.5 * g.length * std::abs(w.z()) + g.radius * std::hypot(w.x(), w.y());
    case GeometryType::kSphere:
      return c + g.radius;
    case GeometryType::kMesh: {
      double best = -std::numeric_limits<double>::infinity();
      if (g.mesh)
        for (const Eigen::Vector3d& q : g.mesh->mesh.vertices) best = std::max(best, (X_RS * q).dot(v));
      return best;
    }
  }
  return -std::numeric_limits<double>::infinity();
}

double LinkSupport(const RobotModel& model, int link, const Eigen::Vector3d& v) {
  double best = -std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_RL = model.LinkPoseInRoot(link);
  for (const Shape& s : model.links[link].collisions) best = std::max(best, ShapeSupport(s, X_RL, v));
  return best;
}

}  // namespace

std::string BundledGripperUrdf() {
  return std::string(SLIP_SOURCE_DIR) + "/assets/robots/robotiq_2f85_tactile/robotiq_2f85_tactile.urdf";
}

double CollisionSupport(const RobotModel& model, const Eigen::Vector3d& direction) {
  double best = -std::numeric_limits<double>::infinity();
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l) best = std::max(best, LinkSupport(model, l, direction));
  return best;
}

double GripperPalmDistance(const RobotModel& gripper) {
  const ErrorSite at{gripper.source_file, 0, "", ""};
  const int pad0 = gripper.FindLink("pad_0"), pad1 = gripper.FindLink("pad_1");
  if (pad0 < 0 || pad1 < 0) ThrowConfigError(at, "gripper without pad_0/pad_1 frames", "see assets/robots/robotiq_2f85_tactile");
  const Eigen::Vector3d p0 = gripper.LinkPoseInRoot(pad0).translation(), p1 = gripper.LinkPoseInRoot(pad1).translation();
  const Eigen::Vector3d mid = 0.5 * (p0 + p1);
  const Eigen::Vector3d axis = (p0 - p1).normalized();
  const Eigen::Vector3d toward = mid - mid.dot(axis) * axis;
  if (toward.norm() < 1e-6) ThrowConfigError(at, "the pads' midpoint lies on the base's origin", "the pads must sit in front of the base");
  const Eigen::Vector3d approach = toward.normalized();
  const double face = LinkSupport(gripper, gripper.root, approach);
  const double palm = mid.dot(approach) - face;
  if (!std::isfinite(face) || !(palm > 0.0))
    ThrowConfigError({gripper.source_file, 0, "link", gripper.links[gripper.root].name},
                     std::isfinite(face) ? fmt::format("the base's collision geometry reaches {:.1f} mm past the pads", -palm * 1e3)
                                         : "the base link has no collision geometry",
                     "the palm must lie behind the pads");
  return palm;
}

double BundledGripperPalmDistance() {
  static const double kPalm = [] {
    UrdfLoadOptions options;
    options.load_meshes = false;  // its base collides as primitives
    options.load_contact_sidecar = false;
    return GripperPalmDistance(*LoadUrdf(BundledGripperUrdf(), options));
  }();
  return kPalm;
}

}  // namespace slip

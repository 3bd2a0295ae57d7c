#pragma once
// URDF text from plain structs, with fixed number formats so the bytes are deterministic.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace slip::asset_gen {

struct UrdfOrigin {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // [rad]
};

struct UrdfInertial {
  UrdfOrigin origin;                                  // com and inertia axes in the link frame
  double mass = 0.0;                                  // [kg]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the com [kg m^2]
};

enum class UrdfGeometryType { kMesh, kBox, kCylinder, kSphere };

struct UrdfGeometry {
  UrdfGeometryType type = UrdfGeometryType::kMesh;
  std::string filename;                            // mesh: package:// or relative path
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box full extents [m]
  double radius = 0.0, length = 0.0;               // cylinder along z, sphere [m]
};

struct UrdfMaterial {
  std::string name;
  Eigen::Vector4d rgba = Eigen::Vector4d::Ones();  // [0..1]
};

struct UrdfShape {
  UrdfOrigin origin;
  UrdfGeometry geometry;
  std::optional<UrdfMaterial> material;  // visuals only
};

struct UrdfLink {
  std::string name;
  std::optional<UrdfInertial> inertial;  // absent: a massless frame
  std::vector<UrdfShape> visuals;
  std::vector<UrdfShape> collisions;
};

struct UrdfJoint {
  std::string name;
  std::string type;  // fixed, revolute, prismatic
  std::string parent, child;
  UrdfOrigin origin;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0, upper = 0.0;      // [rad] or [m]
  double effort = 0.0, velocity = 0.0;  // [N m] or [N]; [rad/s] or [m/s]
  double damping = 0.0, friction = 0.0;
  std::optional<std::string> mimic_joint;             // mimic with multiplier 1, offset 0 ...
  double mimic_multiplier = 1.0, mimic_offset = 0.0;  // ... unless set here
};

struct UrdfRobot {
  std::string name;
  std::vector<std::string> header_comment;  // lines written as XML comments
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
};

/// The complete URDF document.
std::string WriteUrdf(const UrdfRobot& robot);

/// A generated object: link `body` (origin at the COM, `inertial`) drawn by meshes/ID_visual.obj in
/// `rgba` and colliding through meshes/ID_collision.stl, and a `grasp` frame fixed `grasp_below_com`
/// [m] below the origin along -z. `name` = `id`; the header comment is the caller's.
UrdfRobot MeshObjectUrdf(const std::string& id, const UrdfInertial& inertial, const Eigen::Vector4d& rgba,
                         double grasp_below_com);

/// Solid-cylinder inertia about its centre, axis along z: ixx = iyy = m(3r^2+l^2)/12,
/// izz = m r^2/2 [kg m^2].
Eigen::Matrix3d CylinderInertia(double mass, double radius, double length);

/// Solid-box inertia about its centre, full extents `size` [kg m^2].
Eigen::Matrix3d BoxInertia(double mass, const Eigen::Vector3d& size);

}  // namespace slip::asset_gen

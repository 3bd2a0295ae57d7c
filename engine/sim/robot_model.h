#pragma once
// An immutable description of a robot or object as read from URDF (+ contact sidecar).
// Pure data: no Bullet, no urdfdom types. Frames: X_AB is the pose of frame B in frame A.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/sim/contact_material.h"
#include "engine/sim/contact_sidecar.h"
#include "engine/sim/mesh_loader.h"

namespace slip {

/// Mass properties of a link, as in the URDF <inertial> element.
struct Inertial {
  double mass = 0.0;                                         // [kg]
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();    // inertial frame I in link frame L
  Eigen::Matrix3d I_I = Eigen::Matrix3d::Zero();             // inertia about the COM, in frame I [kg m^2]
};

enum class GeometryType { kBox, kCylinder, kSphere, kMesh };

/// One collision or visual shape. Cylinders are along their local z axis (URDF convention).
struct Geometry {
  GeometryType type = GeometryType::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();        // full extents [m]
  double radius = 0.0;                                       // cylinder/sphere [m]
  double length = 0.0;                                       // cylinder [m]
  std::string mesh_file;                                     // absolute path after resolution
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();      // per-axis scale [-]
  std::shared_ptr<const MeshData> mesh;                      // loaded and scaled (kMesh only)
};

struct Shape {
  std::string name;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();    // shape frame S in link frame L
  Geometry geometry;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};                  // visual colour [0..1]
};

struct LinkModel {
  std::string name;
  std::optional<Inertial> inertial;                          // absent: a massless frame
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
  ContactMaterial material;
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// q = multiplier * q_leader + offset.
struct Mimic {
  std::string joint;                                         // leader joint name
  double multiplier = 1.0;
  double offset = 0.0;                                       // [rad] or [m]
};

struct JointModel {
  std::string name;
  JointType type = JointType::kFixed;
  int parent = -1;                                           // index into RobotModel::links
  int child = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();    // joint frame J (= child link frame at q=0) in parent link P
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit axis in J
  double lower = 0.0, upper = 0.0;                           // [rad] or [m]; continuous: -inf..inf
  double velocity_limit = 0.0;                               // [rad/s] or [m/s]; 0 = none given
  double effort_limit = 0.0;                                 // [N m] or [N]; 0 = none given
  double damping = 0.0;                                      // [N m s/rad] or [N s/m]
  double friction = 0.0;                                     // [N m] or [N]
  std::optional<Mimic> mimic;

  bool movable() const { return type != JointType::kFixed; }
};

struct RobotModel {
  std::string name;
  std::string source_file;                                   // the URDF it came from
  std::vector<LinkModel> links;
  std::vector<JointModel> joints;                            // parents before children (tree order)
  int root = 0;                                              // index of the root link
  std::optional<ObjectInfo> object;                          // graspable objects: from the sidecar

  int FindLink(const std::string& name) const;               // -1 if absent
  int FindJoint(const std::string& name) const;              // -1 if absent
  int ParentJointOf(int link) const;                         // -1 for the root
  std::vector<int> MovableJoints() const;                    // tree order
  /// Mass of every link except the root (what an arm moves) [kg].
  double MovingMass() const;
  double TotalMass() const;                                  // [kg]
  bool IsSingleBody() const { return links.size() == 1; }
  /// Pose of link `link` in the root link frame at joint positions q (indexed like joints;
  /// fixed joints ignore their entry; empty q = all zero).
  Eigen::Isometry3d LinkPoseInRoot(int link, const std::vector<double>& q = {}) const;
};

/// Motion of a joint's child frame in its joint frame at position q [rad] or [m].
Eigen::Isometry3d JointMotion(const JointModel& joint, double q);

}  // namespace slip

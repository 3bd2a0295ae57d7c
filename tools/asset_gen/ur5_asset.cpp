#include "tools/asset_gen/ur5_asset.h"

#include <string>
#include <vector>

#include "tools/asset_gen/obj_writer.h"
#include "tools/asset_gen/primitive_meshes.h"
#include "tools/asset_gen/urdf_writer.h"

namespace slip::asset_gen {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSegments = 32;

enum class Paint { kGrey, kBlue, kDark, kNone };  // kNone: collision only

// one rounded cylinder of a link's look, in the link frame
struct Part {
  Axis axis;
  Eigen::Vector3d centre;  // [m]
  double radius;           // [m]
  double length;           // [m]
  double fillet;           // [m]
  Paint paint;
  bool collide;  // also a collision cylinder
};

struct LinkSpec {
  std::string name;       // URDF link name
  std::string mesh_stem;  // meshes/visual/<stem>[_cap|_flange].obj
  double mass;            // [kg], assets/README.md (robots/ur5)
  Eigen::Vector3d com;    // [m], link frame, assets/README.md
  double inertia_radius;  // solid-cylinder model of assets/README.md [m]
  double inertia_length;  // [m]
  Axis inertia_axis;      // cylinder axis of the model: the link's own joint axis
  std::vector<Part> parts;
};

// parts in the classic frames: base_link z up; each link's frame sits on its joint axis
std::vector<LinkSpec> Links() {
  using V = Eigen::Vector3d;
  const Axis y = Axis::kY, z = Axis::kZ;
  const Paint g = Paint::kGrey, b = Paint::kBlue, k = Paint::kDark, none = Paint::kNone;
  // clang-format off
  // name, mesh stem, mass, com, inertia radius, length, axis; parts: axis, centre, r, l, fillet
  return {
      {"base_link", "base", 4.0, V(0, 0, 0), 0.06, 0.05, z,
       {{z, V(0, 0, 0.006), 0.075, 0.012, 0.003, g, true},
        {z, V(0, 0, 0.046), 0.063, 0.068, 0.004, g, true},
        {z, V(0, 0, 0.083), 0.063, 0.006, 0.0015, b, false}}},
      {"shoulder_link", "shoulder", 3.7, V(0, 0.00193, -0.02561), 0.075, 0.178, z,
       {{z, V(0, 0, 0.0285), 0.06, 0.063, 0.006, g, true},
        {y, V(0, 0.0379, 0), 0.06, 0.0758, 0.006, g, true},
        {z, V(0, 0, 0.063), 0.054, 0.006, 0.0015, b, false}}},
      {"upper_arm_link", "upper_arm", 8.393, V(0, -0.024201, 0.2125), 0.06, 0.425, z,
       {{y, V(0, 0, 0), 0.06, 0.12, 0.006, g, true},
        {z, V(0, 0, 0.2125), 0.045, 0.425, 0.002, g, true},
        {y, V(0, -0.01, 0.425), 0.05, 0.12, 0.005, g, true},
        {y, V(0, 0.063, 0), 0.054, 0.006, 0.0015, b, false},
        {y, V(0, 0.053, 0.425), 0.045, 0.006, 0.0015, b, false}}},
      {"forearm_link", "forearm", 2.275, V(0, 0.0265, 0.11993), 0.06, 0.39225, z,
       {{y, V(0, 0.00235, 0), 0.05, 0.0947, 0.005, g, true},
        {z, V(0, 0, 0.196125), 0.038, 0.39225, 0.002, g, true},
        {y, V(0, -0.005, 0.39225), 0.045, 0.08, 0.004, g, true},
        {y, V(0, -0.048, 0), 0.045, 0.006, 0.0015, b, false},
        {y, V(0, -0.048, 0.39225), 0.04, 0.006, 0.0015, b, false}}},
      {"wrist_1_link", "wrist_1", 1.219, V(0, 0.110949, 0.01634), 0.06, 0.12, y,
       {{y, V(0, 0.064, 0), 0.045, 0.058, 0.004, g, true},
        {z, V(0, 0.093, -0.005), 0.045, 0.08, 0.004, g, true},
        {z, V(0, 0.093, -0.048), 0.04, 0.006, 0.0015, b, false}}},
      {"wrist_2_link", "wrist_2", 1.219, V(0, 0.0018, 0.11099), 0.06, 0.12, z,
       {{z, V(0, 0, 0.064825), 0.045, 0.05965, 0.004, g, true},
        {y, V(0, 0, 0.09465), 0.045, 0.09, 0.004, g, true},
        {y, V(0, -0.048, 0.09465), 0.04, 0.006, 0.0015, b, false}}},
      {"wrist_3_link", "wrist_3", 0.1879, V(0, 0.001159, 0), 0.0375, 0.0345, y,
       {{y, V(0, 0.0611, 0), 0.0375, 0.0322, 0.002, g, false},
        {y, V(0, 0.0798, 0), 0.0315, 0.005, 0.001, k, false},
        {y, V(0, 0.06365, 0), 0.0375, 0.0373, 0.0, none, true}}},
  };
  // clang-format on
}

struct JointSpec {
  std::string name, parent, child;
  Eigen::Vector3d xyz, rpy, axis;
  double limit;   // +-limit [rad]
  double effort;  // [N m]
};

// the classic ros-industrial ur5 chain; joint order = RTDE order
std::vector<JointSpec> Joints() {
  using V = Eigen::Vector3d;
  const double h = 0.5 * kPi;
  // clang-format off
  return {
      {"shoulder_pan_joint", "base_link", "shoulder_link",
       V(0, 0, 0.089159), V(0, 0, 0), V(0, 0, 1), 2 * kPi, 150.0},
      {"shoulder_lift_joint", "shoulder_link", "upper_arm_link",
       V(0, 0.13585, 0), V(0, h, 0), V(0, 1, 0), 2 * kPi, 150.0},
      {"elbow_joint", "upper_arm_link", "forearm_link",
       V(0, -0.1197, 0.425), V(0, 0, 0), V(0, 1, 0), kPi, 150.0},
      {"wrist_1_joint", "forearm_link", "wrist_1_link",
       V(0, 0, 0.39225), V(0, h, 0), V(0, 1, 0), 2 * kPi, 28.0},
      {"wrist_2_joint", "wrist_1_link", "wrist_2_link",
       V(0, 0.093, 0), V(0, 0, 0), V(0, 0, 1), 2 * kPi, 28.0},
      {"wrist_3_joint", "wrist_2_link", "wrist_3_link",
       V(0, 0, 0.09465), V(0, 0, 0), V(0, 1, 0), 2 * kPi, 28.0},
  };
  // clang-format on
}

UrdfMaterial MaterialOf(Paint paint) {
  switch (paint) {
    case Paint::kBlue:
      return {"ur_blue", Eigen::Vector4d(0.38, 0.62, 0.84, 1.0)};
    case Paint::kDark:
      return {"ur_dark_grey", Eigen::Vector4d(0.22, 0.22, 0.24, 1.0)};
    case Paint::kGrey:
    case Paint::kNone:
      break;
  }
  return {"ur_light_grey", Eigen::Vector4d(0.78, 0.78, 0.8, 1.0)};
}

const char* SuffixOf(Paint paint) {
  switch (paint) {
    case Paint::kBlue:
      return "_cap";
    case Paint::kDark:
      return "_flange";
    case Paint::kGrey:
    case Paint::kNone:
      break;
  }
  return "";
}

}  // namespace

UrdfRobot AddUr5Asset(AssetFiles& files) {
  UrdfRobot robot;
  robot.name = "ur5";
  robot.header_comment = {
      "UR5 (CB3), generated by slip_asset_gen (tools/asset_gen/ur5_asset.cpp): do not edit.",
      "Classic ros-industrial ur5 link frames; tool0 in base_link = Rz(pi) * T_DH(q).",
      "Masses, COMs and solid-cylinder inertias as assets/README.md (robots/ur5) states them."};

  for (const LinkSpec& spec : Links()) {
    UrdfLink link;
    link.name = spec.name;
    UrdfInertial in;
    in.origin.xyz = spec.com;
    // cylinder model turned so its axis lies along inertia_axis (a permutation of the diagonal)
    const Eigen::Matrix3d r = RotationZTo(spec.inertia_axis);
    in.inertia =
        r * CylinderInertia(spec.mass, spec.inertia_radius, spec.inertia_length) * r.transpose();
    in.mass = spec.mass;
    link.inertial = in;

    // one visual mesh per paint, every part in the link frame
    for (Paint paint : {Paint::kGrey, Paint::kBlue, Paint::kDark}) {
      ShadedMesh mesh;
      for (const Part& p : spec.parts) {
        if (p.paint != paint) continue;
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = RotationZTo(p.axis);
        X.translation() = p.centre;
        AppendMesh(mesh, MakeRoundedCylinder(p.radius, p.length, p.fillet, kSegments), X);
      }
      if (mesh.mesh.triangles.empty()) continue;
      const std::string stem = spec.mesh_stem + SuffixOf(paint);
      AddFile(files, "robots/ur5/meshes/visual/" + stem + ".obj", WriteObj(mesh, stem));
      UrdfShape visual;
      visual.geometry.filename = "package://ur5/meshes/visual/" + stem + ".obj";
      visual.material = MaterialOf(paint);
      link.visuals.push_back(visual);
    }
    for (const Part& p : spec.parts) {
      if (!p.collide) continue;
      UrdfShape c;
      c.origin.xyz = p.centre;
      c.origin.rpy = RpyZTo(p.axis);
      c.geometry.type = UrdfGeometryType::kCylinder;
      c.geometry.radius = p.radius;
      c.geometry.length = p.length;
      link.collisions.push_back(c);
    }
    robot.links.push_back(link);
  }
  UrdfLink tool0;
  tool0.name = "tool0";
  robot.links.push_back(tool0);

  for (const JointSpec& spec : Joints()) {
    UrdfJoint j;
    j.name = spec.name;
    j.type = "revolute";
    j.parent = spec.parent;
    j.child = spec.child;
    j.origin.xyz = spec.xyz;
    j.origin.rpy = spec.rpy;
    j.axis = spec.axis;
    j.lower = -spec.limit;
    j.upper = spec.limit;
    j.effort = spec.effort;
    j.velocity = kPi;
    robot.joints.push_back(j);
  }
  UrdfJoint flange;
  flange.name = "wrist_3_link-tool0_fixed_joint";
  flange.type = "fixed";
  flange.parent = "wrist_3_link";
  flange.child = "tool0";
  flange.origin.xyz = Eigen::Vector3d(0, 0.0823, 0);
  flange.origin.rpy = Eigen::Vector3d(-0.5 * kPi, 0, 0);
  robot.joints.push_back(flange);

  AddFile(files, "robots/ur5/ur5.urdf", WriteUrdf(robot));
  return robot;
}

}  // namespace slip::asset_gen

#include "tools/asset_gen/urdf_writer.h"

#include "tools/asset_gen/number_format.h"

namespace slip::asset_gen {
namespace {

std::string Origin(const UrdfOrigin& o) {
  return "<origin xyz=\"" + Triple(o.xyz, kLengthDecimals) + "\" rpy=\"" +
         Triple(o.rpy, kAngleDecimals) + "\"/>";
}

std::string Geometry(const UrdfGeometry& g) {
  switch (g.type) {
    case UrdfGeometryType::kBox:
      return "<box size=\"" + Triple(g.size, kLengthDecimals) + "\"/>";
    case UrdfGeometryType::kCylinder:
      return "<cylinder radius=\"" + Trimmed(g.radius, kLengthDecimals) + "\" length=\"" +
             Trimmed(g.length, kLengthDecimals) + "\"/>";
    case UrdfGeometryType::kSphere:
      return "<sphere radius=\"" + Trimmed(g.radius, kLengthDecimals) + "\"/>";
    case UrdfGeometryType::kMesh:
      break;
  }
  return "<mesh filename=\"" + g.filename + "\"/>";
}

void Shape(std::string& out, const char* tag, const UrdfShape& s) {
  out += std::string("    <") + tag + ">\n";
  out += "      " + Origin(s.origin) + "\n";
  out += "      <geometry>" + Geometry(s.geometry) + "</geometry>\n";
  if (s.material) {
    const Eigen::Vector4d& c = s.material->rgba;
    out += "      <material name=\"" + s.material->name + "\"><color rgba=\"" + Trimmed(c[0], 4) +
           " " + Trimmed(c[1], 4) + " " + Trimmed(c[2], 4) + " " + Trimmed(c[3], 4) +
           "\"/></material>\n";
  }
  out += std::string("    </") + tag + ">\n";
}

}  // namespace

std::string WriteUrdf(const UrdfRobot& robot) {
  std::string out = "<?xml version=\"1.0\"?>\n";
  for (const std::string& line : robot.header_comment) out += "<!-- " + line + " -->\n";
  out += "<robot name=\"" + robot.name + "\">\n";
  for (const UrdfLink& link : robot.links) {
    if (!link.inertial && link.visuals.empty() && link.collisions.empty()) {
      out += "  <link name=\"" + link.name + "\"/>\n";
      continue;
    }
    out += "  <link name=\"" + link.name + "\">\n";
    if (link.inertial) {
      const UrdfInertial& in = *link.inertial;
      const Eigen::Matrix3d& i = in.inertia;
      out += "    <inertial>\n";
      out += "      " + Origin(in.origin) + "\n";
      out += "      <mass value=\"" + Trimmed(in.mass, 6) + "\"/>\n";
      out += "      <inertia ixx=\"" + Scientific(i(0, 0)) + "\" ixy=\"" + Scientific(i(0, 1)) +
             "\" ixz=\"" + Scientific(i(0, 2)) + "\" iyy=\"" + Scientific(i(1, 1)) + "\" iyz=\"" +
             Scientific(i(1, 2)) + "\" izz=\"" + Scientific(i(2, 2)) + "\"/>\n";
      out += "    </inertial>\n";
    }
    for (const UrdfShape& s : link.visuals) Shape(out, "visual", s);
    for (const UrdfShape& s : link.collisions) Shape(out, "collision", s);
    out += "  </link>\n";
  }
  for (const UrdfJoint& j : robot.joints) {
    out += "  <joint name=\"" + j.name + "\" type=\"" + j.type + "\">\n";
    out += "    <parent link=\"" + j.parent + "\"/>\n";
    out += "    <child link=\"" + j.child + "\"/>\n";
    out += "    " + Origin(j.origin) + "\n";
    if (j.type != "fixed") {
      out += "    <axis xyz=\"" + Triple(j.axis, kLengthDecimals) + "\"/>\n";
      // limits with angle precision so +-2 pi and pi rad/s stay exact to 1e-12
      out += "    <limit lower=\"" + Trimmed(j.lower, kAngleDecimals) + "\" upper=\"" +
             Trimmed(j.upper, kAngleDecimals) + "\" effort=\"" + Trimmed(j.effort, 6) +
             "\" velocity=\"" + Trimmed(j.velocity, kAngleDecimals) + "\"/>\n";
      out += "    <dynamics damping=\"" + Trimmed(j.damping, 6) + "\" friction=\"" +
             Trimmed(j.friction, 6) + "\"/>\n";
      if (j.mimic_joint) {
        out += "    <mimic joint=\"" + *j.mimic_joint + "\" multiplier=\"" +
               Trimmed(j.mimic_multiplier, 6) + "\" offset=\"" + Trimmed(j.mimic_offset, 6) +
               "\"/>\n";
      }
    }
    out += "  </joint>\n";
  }
  out += "</robot>\n";
  return out;
}

Eigen::Matrix3d CylinderInertia(double mass, double radius, double length) {
  const double side = mass * (3.0 * radius * radius + length * length) / 12.0;
  return Eigen::Vector3d(side, side, 0.5 * mass * radius * radius).asDiagonal();
}

Eigen::Matrix3d BoxInertia(double mass, const Eigen::Vector3d& size) {
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  return (mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()))
      .asDiagonal();
}

UrdfRobot MeshObjectUrdf(const std::string& id, const UrdfInertial& inertial, const Eigen::Vector4d& rgba,
                         double grasp_below_com) {
  UrdfRobot robot;
  robot.name = id;
  UrdfLink body;
  body.name = "body";
  body.inertial = inertial;
  UrdfShape visual;
  visual.geometry.filename = "meshes/" + id + "_visual.obj";
  visual.material = UrdfMaterial{id + "_colour", rgba};
  body.visuals = {visual};
  UrdfShape collision;
  collision.geometry.filename = "meshes/" + id + "_collision.stl";
  body.collisions = {collision};
  UrdfLink grasp;
  grasp.name = "grasp";
  robot.links = {body, grasp};
  UrdfJoint joint;
  joint.name = "grasp_joint";
  joint.type = "fixed";
  joint.parent = "body";
  joint.child = "grasp";
  joint.origin.xyz = Eigen::Vector3d(0.0, 0.0, -grasp_below_com);
  robot.joints = {joint};
  return robot;
}

}  // namespace slip::asset_gen

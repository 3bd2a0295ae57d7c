#include "tools/slipsim/inspect_command.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <iostream>
#include <memory>

#include "engine/sim/rigid_body_groups.h"
#include "engine/sim/urdf_loader.h"

namespace slip::cli {
namespace {

const char* JointTypeName(JointType t) {
  switch (t) {
    case JointType::kFixed: return "fixed";
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "?";
}

const char* GeometryName(GeometryType t) {
  switch (t) {
    case GeometryType::kBox: return "box";
    case GeometryType::kCylinder: return "cylinder";
    case GeometryType::kSphere: return "sphere";
    case GeometryType::kMesh: return "mesh";
  }
  return "?";
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json ToJson(const RobotModel& m) {
  nlohmann::json links = nlohmann::json::array();
  for (const LinkModel& l : m.links) {
    nlohmann::json j{{"name", l.name}};
    if (l.inertial) {
      const Inertial& in = *l.inertial;
      j["mass_kg"] = in.mass;
      j["com_m"] = Vec(in.X_LI.translation());
      const Eigen::Matrix3d I = in.X_LI.linear() * in.I_I * in.X_LI.linear().transpose();
      j["inertia_kg_m2"] = {{"ixx", I(0, 0)}, {"iyy", I(1, 1)}, {"izz", I(2, 2)},
                            {"ixy", I(0, 1)}, {"ixz", I(0, 2)}, {"iyz", I(1, 2)}};
    } else {
      j["mass_kg"] = nullptr;
    }
    auto shapes = [](const std::vector<Shape>& list) {
      nlohmann::json out = nlohmann::json::array();
      for (const Shape& s : list) {
        nlohmann::json sj{{"type", GeometryName(s.geometry.type)}};
        if (s.geometry.type == GeometryType::kMesh) {
          sj["file"] = s.geometry.mesh_file;
          if (s.geometry.mesh) {
            sj["vertices"] = s.geometry.mesh->mesh.vertices.size();
            sj["triangles"] = s.geometry.mesh->mesh.triangles.size();
          }
        }
        out.push_back(sj);
      }
      return out;
    };
    j["visuals"] = shapes(l.visuals);
    j["collisions"] = shapes(l.collisions);
    links.push_back(j);
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const JointModel& jm : m.joints) {
    nlohmann::json j{{"name", jm.name}, {"type", JointTypeName(jm.type)},
                     {"parent", m.links[jm.parent].name}, {"child", m.links[jm.child].name}};
    if (jm.movable()) {
      j["axis"] = Vec(jm.axis);
      if (jm.type != JointType::kContinuous) j["limits"] = {{"lower", jm.lower}, {"upper", jm.upper}};
      j["velocity_limit"] = jm.velocity_limit;
      j["effort_limit"] = jm.effort_limit;
    }
    if (jm.mimic) j["mimic"] = {{"joint", jm.mimic->joint}, {"multiplier", jm.mimic->multiplier},
                                {"offset", jm.mimic->offset}};
    joints.push_back(j);
  }
  nlohmann::json movable = nlohmann::json::array();
  for (int k : m.MovableJoints()) movable.push_back(m.joints[k].name);
  nlohmann::json out{{"name", m.name},
                     {"file", m.source_file},
                     {"links", links},
                     {"joints", joints},
                     {"movable_joints", movable},
                     {"dof", movable.size()},
                     {"total_mass_kg", m.TotalMass()},
                     {"moving_mass_kg", m.MovingMass()},
                     {"rigid_bodies", GroupRigidBodies(m).size()},
                     {"simulated_as", m.MovableJoints().empty() ? "free rigid body" : "fixed-base multibody"}};
  if (m.object) {
    out["object"] = {{"id", m.object->id}, {"description", m.object->description},
                     {"surface_radius_m", m.object->surface_radius}, {"deformable", m.object->deformable},
                     {"grasp_frame", m.object->grasp_frame}};
  }
  return out;
}

void PrintText(const RobotModel& m) {
  fmt::print("{} ({})\n", m.name, m.source_file);
  fmt::print("simulated as: {}, {} rigid bodies, {} moving joints\n",
             m.MovableJoints().empty() ? "free rigid body" : "fixed-base multibody", GroupRigidBodies(m).size(),
             m.MovableJoints().size());
  fmt::print("\nlinks ({}):\n", m.links.size());
  fmt::print("  {:<24} {:>9} {:>30} {:>34}\n", "name", "mass kg", "com [m]", "inertia diag [kg m^2]");
  for (const LinkModel& l : m.links) {
    if (!l.inertial) {
      fmt::print("  {:<24} {:>9}\n", l.name, "frame");
      continue;
    }
    const Inertial& in = *l.inertial;
    const Eigen::Vector3d c = in.X_LI.translation();
    const Eigen::Matrix3d I = in.X_LI.linear() * in.I_I * in.X_LI.linear().transpose();
    fmt::print("  {:<24} {:>9.4f} ({:>8.5f},{:>8.5f},{:>8.5f}) ({:>9.6f},{:>9.6f},{:>9.6f})\n", l.name, in.mass,
               c.x(), c.y(), c.z(), I(0, 0), I(1, 1), I(2, 2));
  }
  fmt::print("\njoints ({}):\n", m.joints.size());
  for (const JointModel& j : m.joints) {
    fmt::print("  {:<24} {:<10} {} -> {}", j.name, JointTypeName(j.type), m.links[j.parent].name,
               m.links[j.child].name);
    if (j.movable()) {
      fmt::print("  axis ({:.3f} {:.3f} {:.3f})", j.axis.x(), j.axis.y(), j.axis.z());
      if (j.type != JointType::kContinuous) fmt::print("  limits [{:.4f}, {:.4f}]", j.lower, j.upper);
      fmt::print("  vel {:.3f}  effort {:.1f}", j.velocity_limit, j.effort_limit);
    }
    if (j.mimic) fmt::print("  mimics {} x{:.3f}", j.mimic->joint, j.mimic->multiplier);
    fmt::print("\n");
  }
  fmt::print("\ntotal mass {:.4f} kg, moving mass {:.4f} kg (all but the root link)\n", m.TotalMass(), m.MovingMass());
}

}  // namespace

void AddInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect", "Print a URDF's links, joints, masses and inertias");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "URDF file")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->callback([file, json] {
    const auto model = LoadUrdf(*file);
    if (*json) {
      std::cout << ToJson(*model).dump(2) << "\n";
    } else {
      PrintText(*model);
    }
  });
}

}  // namespace slip::cli

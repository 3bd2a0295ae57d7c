#include "tools/slipsim/inspect_command.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <iostream>
#include <memory>

#include "engine/core/config_error.h"
#include "engine/sim/object_defaults.h"
#include "engine/sim/rigid_body_groups.h"
#include "engine/sim/urdf_loader.h"
#include "tools/slipsim/object_options.h"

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

// the model as loaded; a single body also as the object to grasp it would be, or why not
struct Inspected {
  std::shared_ptr<const RobotModel> model;
  std::string not_graspable;  // why it cannot be grasped ("" = it can, or it is a robot)
};

Inspected Inspect(const std::string& file) {
  Inspected out{LoadUrdf(file), ""};
  if (!IsGraspableBody(*out.model)) return out;
  try {
    out.model = LoadObjectUrdf(file);
  } catch (const ConfigError& e) {
    out.not_graspable = e.what();
  }
  return out;
}

nlohmann::json ToJson(const RobotModel& m, const std::string& not_graspable) {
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
    const ObjectInfo& o = *m.object;
    const ContactMaterial& mat = m.links[m.root].material;
    out["object"] = {{"id", o.id}, {"description", o.description},
                     {"surface_radius_m", o.surface_radius}, {"deformable", o.deformable},
                     {"grasp_frame", o.grasp_frame}, {"width_m", o.width}, {"com_distance_m", o.com_distance},
                     {"material", o.material}, {"lateral_friction", mat.lateral_friction},
                     {"patch_length_m", mat.patch_length}, {"patch_width_m", mat.patch_width},
                     {"inferred", o.inferred}, {"material_inferred", o.material_inferred}, {"grasp_note", o.grasp_note}};
    const int grasp = m.FindLink(o.grasp_frame);
    if (grasp >= 0) {
      const Eigen::Isometry3d X = m.LinkPoseInRoot(grasp);
      out["object"]["grasp_origin_m"] = Vec(X.translation());
      out["object"]["grasp_axis"] = Vec(X.linear().col(0));
      out["object"]["long_axis"] = Vec(X.linear().col(2));
    }
  }
  if (!not_graspable.empty()) out["not_graspable"] = not_graspable;
  return out;
}

void PrintText(const RobotModel& m, const std::string& not_graspable) {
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
  if (m.object && m.object->width > 0.0) {
    const ObjectInfo& o = *m.object;
    const ContactMaterial& mat = m.links[m.root].material;
    const Eigen::Isometry3d X = m.LinkPoseInRoot(m.FindLink(o.grasp_frame));
    const Eigen::Vector3d p = X.translation() * 1e3;
    fmt::print("\nas an object to grasp (slip, gridsearch, evaluate, scenes):\n");
    fmt::print("  grasp frame '{}' at ({:.3f}, {:.3f}, {:.3f}) mm, {:.1f} mm wide across its x axis, surface radius "
               "{:.3f} mm, COM {:.1f} mm from the grasp axis\n",
               o.grasp_frame, p.x(), p.y(), p.z(), o.width * 1e3, o.surface_radius * 1e3, o.com_distance * 1e3);
    fmt::print("  material {}: friction {:g}, patch {:g} x {:g} mm, {}\n", o.material, mat.lateral_friction,
               mat.patch_length * 1e3, mat.patch_width * 1e3, mat.deformable ? "deformable" : "rigid");
    const std::vector<std::string> inferred = InferredValues(m);
    for (const std::string& v : inferred) fmt::print("  inferred: {}\n", v);
    if (inferred.empty()) fmt::print("  every value from its contact sidecar\n");
  } else if (!not_graspable.empty()) {
    fmt::print("\nnot an object to grasp: {}\n", not_graspable);
  }
}

}  // namespace

void AddInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect", "Print a URDF's links, joints, masses and inertias");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "URDF file")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([file, json] {
    const Inspected in = Inspect(*file);
    if (*json) {
      std::cout << ToJson(*in.model, in.not_graspable).dump(2) << "\n";
    } else {
      PrintText(*in.model, in.not_graspable);
    }
  });
}

}  // namespace slip::cli

#pragma once
// The contact sidecar: <urdf stem>.contact.yaml next to a URDF (format in assets/README.md).

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/sim/contact_material.h"

namespace slip {

/// What a graspable object's sidecar says about it, completed by the object defaults
/// (engine/sim/object_defaults.h) for the values it leaves out.
struct ObjectInfo {
  std::string id;
  std::string description;
  int paper_object = 0;               // Table I column, 0 = not from the paper
  double mass = 0.0;                  // [kg] as listed (the URDF inertial is authoritative)
  double surface_radius = 0.0;        // [m] at the grasp (half the width across the grasp axis)
  bool deformable = false;
  std::string grasp_frame = "grasp";  // link name of the grasp frame
  double com_distance = 0.0;          // [m] COM from the grasp axis, as listed
  std::string material;               // preset for the material values the sidecar leaves out ("" = none named)
  // the grasp frame's pose in the body link when no URDF link is named (the loader adds the link)
  std::optional<std::array<double, 3>> grasp_xyz;  // origin [m]
  std::optional<std::array<double, 3>> grasp_rpy;  // roll, pitch, yaw as in URDF [rad]
  double width = 0.0;                 // [m] measured across the grasp axis at the grasp (0 = not measured)
  std::vector<std::string> inferred;           // object keys whose values were inferred
  std::vector<std::string> material_inferred;  // body link material keys taken from the preset
  std::string grasp_note;  // why an inferred grasp moved from the default offset, or why it could not ("" = neither)
};

struct ContactSidecar {
  std::map<std::string, ContactMaterial> links;
  std::map<std::string, std::set<std::string>> link_keys;  // the keys each link entry gives
  std::optional<ObjectInfo> object;
  std::set<std::string> object_keys;                       // the keys the object block gives
};

/// The material keys of a link entry, in the order the sidecar documents them.
const std::vector<std::string>& SidecarMaterialKeys();

/// Path of the sidecar belonging to `urdf_file` (whether or not it exists).
std::string ContactSidecarPath(const std::string& urdf_file);

/// Reads a sidecar. Unknown keys, wrong types and out-of-range values throw ConfigError
/// with the file and line.
ContactSidecar LoadContactSidecar(const std::string& file);

}  // namespace slip

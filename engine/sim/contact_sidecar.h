#pragma once
// The contact sidecar: <urdf stem>.contact.yaml next to a URDF (format in assets/README.md).

#include <map>
#include <optional>
#include <string>

#include "engine/sim/contact_material.h"

namespace slip {

/// What a graspable object's sidecar says about it (informational, for tools and reports).
struct ObjectInfo {
  std::string id;
  std::string description;
  int paper_object = 0;               // Table I column, 0 = not from the paper
  double mass = 0.0;                  // [kg] as listed (the URDF inertial is authoritative)
  double surface_radius = 0.0;        // [m] at the grasp
  bool deformable = false;
  std::string grasp_frame = "grasp";  // link name of the grasp frame
  double com_distance = 0.0;          // [m] COM from the grasp axis, as listed
};

struct ContactSidecar {
  std::map<std::string, ContactMaterial> links;
  std::optional<ObjectInfo> object;
};

/// Path of the sidecar belonging to `urdf_file` (whether or not it exists).
std::string ContactSidecarPath(const std::string& urdf_file);

/// Reads a sidecar. Unknown keys, wrong types and out-of-range values throw ConfigError
/// with the file and line.
ContactSidecar LoadContactSidecar(const std::string& file);

}  // namespace slip

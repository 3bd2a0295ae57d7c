#pragma once
// URDF -> RobotModel, with urdfdom. Also reads the contact sidecar (<stem>.contact.yaml) and
// loads every referenced mesh, so a model that loads is complete and valid.

#include <memory>
#include <optional>
#include <string>

#include "engine/sim/object_defaults.h"
#include "engine/sim/robot_model.h"

namespace slip {

struct UrdfLoadOptions {
  bool load_meshes = true;        // load (and so validate) every mesh the URDF references
  bool load_contact_sidecar = true;
  /// Set: the model is an object to grasp, completed with these defaults (CompleteObject).
  std::optional<ObjectDefaults> complete_object;
};

/// Loads a URDF file. Throws ConfigError (`file:line: element 'name': problem: hint`) on a
/// missing file, malformed XML, a NaN or infinite number in any numeric attribute (naming the
/// attribute and its element), unknown or unsupported joint type, a moving link without
/// inertial, a non-positive or non-finite mass, a non-physical inertia, a mesh path that does
/// not resolve, a broken or empty mesh, or a bad contact sidecar.
std::shared_ptr<const RobotModel> LoadUrdf(const std::string& file, const UrdfLoadOptions& options = {});

/// Same, from XML text; `file` names it in messages and anchors relative paths.
std::shared_ptr<const RobotModel> LoadUrdfString(const std::string& xml, const std::string& file,
                                                 const UrdfLoadOptions& options = {});

}  // namespace slip

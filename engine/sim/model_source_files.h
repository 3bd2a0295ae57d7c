#pragma once
// The files whose bytes decide a model as the simulator loads it, for run fingerprints: a resumed or
// merged run must not reuse results computed from another version of an object, its contact
// sidecar or a mesh.

#include <string>
#include <vector>

#include "engine/sim/slip_rig.h"

namespace slip {

/// The URDF, its contact sidecar when one exists, and every mesh its links reference, each once, in
/// that order (meshes sorted). Throws ConfigError as LoadUrdf does for a URDF that does not load.
std::vector<std::string> ModelSourceFiles(const std::string& urdf_file);

/// The rig's arm and gripper (the bundled ones where the config names none) and each of `object_urdfs`,
/// as ModelSourceFiles, in that order.
std::vector<std::string> SlipRigSourceFiles(const SlipRigConfig& config, const std::vector<std::string>& object_urdfs);

/// What the process's object defaults (ProcessObjectDefaults: --material, --grasp-offset-mm) make of a
/// URDF without a sidecar, as one line for a fingerprint: "material=plastic grasp_offset_m=auto".
std::string ProcessObjectDefaultsText();

}  // namespace slip

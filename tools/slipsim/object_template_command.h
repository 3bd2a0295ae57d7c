#pragma once
// `slipsim object-template FILE.urdf [--force]`: writes the contact sidecar slipsim infers for an
// object URDF, commented, every value with its unit, for the user to edit.

#include <CLI/CLI.hpp>
#include <string>

namespace slip {
struct RobotModel;
}

namespace slip::cli {

void AddObjectTemplateCommand(CLI::App& app);

/// The sidecar text of a completed object model (LoadObjectUrdf): every material and object key
/// with the value the simulator uses; read back, it gives the same model.
std::string ObjectSidecarText(const RobotModel& model);

}  // namespace slip::cli

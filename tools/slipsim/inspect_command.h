#pragma once
// `slipsim inspect FILE.urdf [--json]`: links, joints, masses and inertias of a URDF.

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddInspectCommand(CLI::App& app);
}

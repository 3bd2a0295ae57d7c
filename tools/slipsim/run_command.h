#pragma once
// `slipsim run SCENE.yaml [--json]`: runs a scene headless and prints a summary.

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddRunCommand(CLI::App& app);
}

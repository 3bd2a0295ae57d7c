#pragma once
// `slipsim randomize-objects --spec FILE.yaml --count N --seed S --out DIR [--json]`: writes a pool of
// generated objects (domain randomization) and prints their URDF paths.

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddRandomizeObjectsCommand(CLI::App& app);
}  // namespace slip::cli

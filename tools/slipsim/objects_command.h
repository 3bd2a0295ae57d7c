#pragma once
// `slipsim objects [--json]`: the bundled objects (the paper's Table I) and where their URDFs are.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace slip::cli {
void AddObjectsCommand(CLI::App& app);
/// URDF files of the bundled objects, assets/objects/<id>/<id>.urdf, sorted by id.
std::vector<std::string> BundledObjectUrdfs();
}  // namespace slip::cli

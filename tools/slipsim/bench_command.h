#pragma once
// `slipsim bench`: the headless benchmark of the stopping experiment and the two dynamic experiments.

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddBenchCommand(CLI::App& app);
}  // namespace slip::cli

#pragma once
// `slipsim evaluate`: the paper's stopping experiment (Fig. 8) over objects, trials and controllers.

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddEvaluateCommand(CLI::App& app);
}  // namespace slip::cli

#pragma once
// `slipsim slip` (one free slip) and `slipsim gridsearch` (the opening per object).

#include <CLI/CLI.hpp>

namespace slip::cli {
void AddSlipCommand(CLI::App& app);
void AddGridSearchCommand(CLI::App& app);
}  // namespace slip::cli

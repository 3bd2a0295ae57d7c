#pragma once
// `slipsim slip` (one free slip) and `slipsim gridsearch` (the opening per object).

#include <CLI/CLI.hpp>

#include "engine/scenario/slip_procedure.h"

namespace slip::cli {
/// Prints a slip's summary (text) or its JSON, trajectory included.
void PrintSlipResult(const SlipResult& r, const SlipRigConfig& rig, const SlipProcedureConfig& p, bool json);
void AddSlipCommand(CLI::App& app);
void AddGridSearchCommand(CLI::App& app);
}  // namespace slip::cli

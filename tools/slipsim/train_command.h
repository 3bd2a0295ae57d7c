#pragma once
#include <CLI/CLI.hpp>

namespace slip::cli {

/// `slipsim train`: the DPM from an HDF5 dataset -> model file.
void AddTrainCommand(CLI::App& app);

}  // namespace slip::cli

#pragma once
#include <CLI/CLI.hpp>

namespace slip::cli {

/// `slipsim collect`: demonstrations of a 180 deg slip on the training objects -> HDF5 dataset.
void AddCollectCommand(CLI::App& app);

}  // namespace slip::cli

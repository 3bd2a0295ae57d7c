#pragma once
#include <CLI/CLI.hpp>

namespace slip::cli {

/// `slipsim dataset-stats`: a dataset's label samples per 1 deg bin (with the bootstrap of the least bin)
/// and per object its slips' rotation time, rest angle and fastest turn.
void AddDatasetStatsCommand(CLI::App& app);

}  // namespace slip::cli

#pragma once
#include <CLI/CLI.hpp>

namespace slip::cli {

/// `slipsim analyze`: the paper's MC-dropout analysis of a model on a dataset's test split.
void AddAnalyzeCommand(CLI::App& app);

}  // namespace slip::cli

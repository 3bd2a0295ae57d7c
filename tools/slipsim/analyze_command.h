#pragma once
#include <CLI/CLI.hpp>

namespace slip::cli {

void AddAnalyzeCommand(CLI::App& app);

}  // namespace slip::cli

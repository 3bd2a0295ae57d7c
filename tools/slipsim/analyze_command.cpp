#include "tools/slipsim/analyze_command.h"

namespace slip::cli {

void AddAnalyzeCommand(CLI::App& app) { app.add_subcommand("analyze", "(not yet implemented)"); }

}  // namespace slip::cli

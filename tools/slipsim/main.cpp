// slipsim: the command-line interface (git-style subcommands).

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <iostream>

#include "engine/core/config_error.h"
#include "tools/slipsim/analyze_command.h"
#include "tools/slipsim/bench_command.h"
#include "tools/slipsim/bridge_command.h"
#include "tools/slipsim/collect_command.h"
#include "tools/slipsim/dataset_stats_command.h"
#include "tools/slipsim/evaluate_command.h"
#include "tools/slipsim/inspect_command.h"
#include "tools/slipsim/object_template_command.h"
#include "tools/slipsim/objects_command.h"
#include "tools/slipsim/randomize_objects_command.h"
#include "tools/slipsim/render_command.h"
#include "tools/slipsim/run_command.h"
#include "tools/slipsim/serve_command.h"
#include "tools/slipsim/slip_command.h"
#include "tools/slipsim/train_command.h"
#include "tools/slipsim/training_program.h"
#include "tools/slipsim/view_command.h"
#include "tools/slipsim/cli_main.h"
#include "slip_build_info.h"

int main(int argc, char** argv) {
  CLI::App app{"slipsim: simulate, learn and control in-hand slip (UR5 + Robotiq 2F-85 with tactile fingertips)"};
  app.set_version_flag("--version", SLIP_VERSION);
  app.require_subcommand(1);
  slip::cli::AddInspectCommand(app);
  slip::cli::AddRunCommand(app);
  slip::cli::AddRenderCommand(app);
  slip::cli::AddViewCommand(app);
  slip::cli::AddObjectsCommand(app);
  slip::cli::AddObjectTemplateCommand(app);
  slip::cli::AddRandomizeObjectsCommand(app);
  slip::cli::AddSlipCommand(app);
  slip::cli::AddGridSearchCommand(app);
  slip::cli::AddCollectCommand(app);
  slip::cli::AddDatasetStatsCommand(app);
  // the training runs in slipsim_train (LibTorch): this process hands it the command line
  slip::cli::AddTrainCommand(app, [argv](const slip::cli::TrainOptions&) { slip::cli::ExecTrainingProgram(argv); });
  slip::cli::AddAnalyzeCommand(app);
  slip::cli::AddBenchCommand(app);
  slip::cli::AddEvaluateCommand(app);
  slip::cli::AddServeCommand(app);
  slip::cli::AddBridgeCommand(app);
  return slip::cli::ParseAndRun(app, argc, argv);
}

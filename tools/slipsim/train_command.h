#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "engine/dpm/dpm_training.h"
#include "engine/scale/sharded_run.h"

namespace slip::cli {

/// What `slipsim train` was asked for.
struct TrainOptions {
  std::string data, out;
  DpmTrainConfig config;
  bool json = false;
  bool quiet = false;
  std::string sweep;             // a hyper-parameter sweep file: --out names its results (JSON)
  scale::ShardedRunOptions run;  // the sweep's blocks and processes
};

/// `slipsim train`: the DPM from an HDF5 dataset -> model files. Declared once for both programs:
/// in slipsim, `run` hands the command line to slipsim_train; in slipsim_train, `run` trains.
void AddTrainCommand(CLI::App& app, std::function<void(const TrainOptions&)> run);

}  // namespace slip::cli

#pragma once
// `slipsim train --sweep SWEEP.yaml`: a hyper-parameter search. The sweep file lists values per
// setting; every combination is one configuration, one item of a sharded run (threads and MPI
// processes, blocks, --resume). A process trains one configuration at a time on one LibTorch thread
// (LibTorch's random generator is the process's: two trainings at once would share it), so a result
// does not depend on who ran it; `mpirun -np N` trains N at once and writes its model to OUT.models/config_NNNN.pt; the results (settings,
// best epoch, validation loss and RMSE, no timings) go to OUT (JSON), in configuration order, with
// the best configuration named.
//
// Sweep file (YAML): any of hidden, dense1, dense2, dropout, lr, batch, seed, epochs, patience, each a
// list of values, e.g. {hidden: [32, 64], dropout: [0.1, 0.2], lr: [0.001, 0.0003]}; settings not
// listed keep the command line's values.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/dpm/dpm_training.h"
#include "tools/slipsim/train_command.h"

namespace slip::cli {

struct TrainSweepConfiguration {
  DpmTrainConfig config;
  nlohmann::json settings;  // the swept values of this configuration
};

/// Every combination of the file's values over `base` (the first key varies slowest). Throws
/// ConfigError naming the file and key for an unknown key, a value out of range or an empty list.
std::vector<TrainSweepConfiguration> ReadTrainSweep(const std::string& path, const DpmTrainConfig& base);

/// Trains one configuration (`train`), saving its model with `save(path, result)`.
using SweepTrainer = std::function<DpmTrainResult(const DpmTrainConfig&)>;
using SweepSaver = std::function<void(const std::string& path, const DpmTrainResult&)>;
void RunTrainSweep(const TrainOptions& options, const SweepTrainer& train, const SweepSaver& save);

}  // namespace slip::cli

// slipsim_train: the one program that links LibTorch. `slipsim train ARGS` execs it with the same
// command line (training_program.h), so every other command of slipsim starts without loading
// LibTorch; it can also be run directly (`slipsim_train train ARGS`).

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_reader.h"
#include "engine/dpm/dpm_model_archive.h"
#include "engine/dpm/dpm_training.h"
#include "engine/dpm/dpm_weight_file.h"
#include "tools/slipsim/cli_main.h"
#include "tools/slipsim/peak_rss.h"
#include "slip_build_info.h"
#include "tools/slipsim/progress_line.h"
#include "tools/slipsim/train_command.h"
#include "tools/slipsim/train_sweep.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

void RunTrain(const TrainOptions& o) {
  if (!o.sweep.empty()) {
    DpmDatasetReader data(o.data);
    RunTrainSweep(
        o, [&](const DpmTrainConfig& c) { return TrainDpm(data, c); },
        [](const std::string& path, const DpmTrainResult& r) { SaveDpmModel(path, r.model); });
    return;
  }
  // streams the file: the index in memory, each demo read once for the windows it holds
  const auto t0 = std::chrono::steady_clock::now();
  DpmDatasetReader reader(o.data);
  const double index_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ProgressLine bar(!o.quiet);
  const DpmTrainResult r = TrainDpm(reader, o.config, [&](const DpmEpochReport& e, int batch, int batches) {
    const std::string val = batch == batches ? fmt::format("val {:.4f} ({:.1f} deg rmse){}", e.validation_loss,
                                                           e.validation_rmse * kRadToDeg, e.best ? " *" : "")
                                             : std::string();
    bar.Update(fmt::format("epoch {}", e.epoch), batch, batches, fmt::format("train {:.4f} {}", e.train_loss, val));
    if (batch == batches) bar.Finish();
  });
  bar.Finish();
  SaveDpmModel(o.out, r.model);
  const std::string weights = DpmWeightFilePath(o.out);
  const DpmEpochReport& best = r.epochs[r.best_epoch - 1];
  const DpmSplit& s = r.data.split;
  double epoch_sum = 0.0;
  for (const DpmEpochReport& e : r.epochs) epoch_sum += e.epoch_seconds;
  const double per_epoch = epoch_sum / static_cast<double>(r.epochs.size());
  const double peak_rss = PeakRssBytes();
  if (o.json) {
    nlohmann::json j = nlohmann::json::parse(r.model.metadata_json);
    j.erase("normalization");
    j["out"] = o.out;
    j["weights"] = weights;
    j["peak_rss_bytes"] = peak_rss;
    j["seconds_per_epoch"] = per_epoch;
    j["index_seconds"] = index_seconds;
    j["data_seconds"] = r.data_seconds;
    std::cout << j.dump(1) << "\n";
  } else {
    fmt::print("{} windows -> {} balanced: {} train / {} validation / {} test examples from {} / {} / {} demos\n",
               r.data.windows, r.data.balanced.size(), s.train.size(), s.validation.size(), s.test.size(),
               s.train_demos.size(), s.validation_demos.size(), s.test_demos.size());
    fmt::print("best epoch {} of {}: validation loss {:.4f} (rmse {:.2f} deg over 20 steps), {:.1f} s -> {} and {}\n",
               r.best_epoch, r.epochs.size(), best.validation_loss, best.validation_rmse * kRadToDeg,
               r.epochs.back().seconds, o.out, weights);
    fmt::print("{} demos streamed from {}: index read in {:.1f} s, examples in {:.1f} s, {:.1f} s per epoch, peak "
               "memory {:.0f} MiB\n",
               reader.index().demos.size(), o.data, index_seconds, r.data_seconds, per_epoch, peak_rss / (1024.0 * 1024.0));
  }
}

}  // namespace
}  // namespace slip::cli

int main(int argc, char** argv) {
  CLI::App app{"slipsim_train: the DPM's training (LibTorch); `slipsim train` runs it"};
  app.set_version_flag("--version", SLIP_VERSION);
  app.require_subcommand(1);
  slip::cli::AddTrainCommand(app, slip::cli::RunTrain);
  return slip::cli::ParseAndRun(app, argc, argv);
}

#include "tools/slipsim/train_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/dpm/dpm_dataset_file.h"
#include "engine/dpm/dpm_model_file.h"
#include "engine/dpm/dpm_training.h"
#include "tools/slipsim/progress_line.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

struct TrainOptions {
  std::string data, out;
  DpmTrainConfig config;
  bool json = false;
  bool quiet = false;
};

void RunTrain(const TrainOptions& o) {
  const DpmDataset dataset = ReadDpmDataset(o.data);
  ProgressLine bar(!o.quiet);
  const DpmTrainResult r = TrainDpm(dataset, o.config, [&](const DpmEpochReport& e, int batch, int batches) {
    const std::string val = batch == batches ? fmt::format("val {:.4f} ({:.1f} deg rmse){}", e.validation_loss,
                                                           e.validation_rmse * kRadToDeg, e.best ? " *" : "")
                                             : std::string();
    bar.Update(fmt::format("epoch {}", e.epoch), batch, batches, fmt::format("train {:.4f} {}", e.train_loss, val));
    if (batch == batches) bar.Finish();
  });
  bar.Finish();
  SaveDpmModel(o.out, r.model);
  const DpmEpochReport& best = r.epochs[r.best_epoch - 1];
  const DpmSplit& s = r.data.split;
  if (o.json) {
    nlohmann::json j = nlohmann::json::parse(r.model.metadata_json);
    j.erase("normalization");
    j["out"] = o.out;
    std::cout << j.dump(1) << "\n";
  } else {
    fmt::print("{} windows -> {} balanced: {} train / {} validation / {} test examples from {} / {} / {} demos\n",
               r.data.windows, r.data.balanced.size(), s.train.size(), s.validation.size(), s.test.size(),
               s.train_demos.size(), s.validation_demos.size(), s.test_demos.size());
    fmt::print("best epoch {} of {}: validation loss {:.4f} (rmse {:.2f} deg over 20 steps), {:.1f} s -> {}\n",
               r.best_epoch, r.epochs.size(), best.validation_loss, best.validation_rmse * kRadToDeg,
               r.epochs.back().seconds, o.out);
  }
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  DpmTrainConfig& c = o->config;
  auto* cmd = app.add_subcommand("train", "Train the Deep Predictive Model on a collected dataset");
  cmd->add_option("--data", o->data, "Dataset file from `slipsim collect`")->required();
  cmd->add_option("--out", o->out, "Model file to write (.pt)")->required();
  cmd->add_option("--hidden", c.architecture.lstm_hidden, "Units per LSTM layer")->check(CLI::Range(1, 1024));
  cmd->add_option("--dense1", c.architecture.dense1, "Units of the first dense layer")->check(CLI::Range(1, 4096));
  cmd->add_option("--dense2", c.architecture.dense2, "Units of the second dense layer")->check(CLI::Range(1, 4096));
  cmd->add_option("--dropout", c.architecture.dropout, "Dropout probability between the dense layers")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--epochs", c.max_epochs, "Most epochs")->check(CLI::Range(1, 10000));
  cmd->add_option("--patience", c.patience, "Early stopping: epochs without a better validation loss")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--batch", c.batch_size, "Minibatch size")->check(CLI::Range(1, 65536));
  cmd->add_option("--lr", c.learning_rate, "Adam learning rate")->check(CLI::Range(1e-6, 1.0));
  cmd->add_option("--max-seconds", c.max_seconds, "Stop after this much training time (0 = no limit) [s]")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--seed", c.seed, "Seed of the weights and batch order");
  cmd->add_option("--data-seed", c.data.seed, "Seed of the balancing and the split by demonstration");
  cmd->add_option("--threads", c.threads, "LibTorch threads (0 = all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--json", o->json, "Print the training record as JSON");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { RunTrain(*o); });
}

}  // namespace slip::cli

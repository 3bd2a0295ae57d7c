#include "tools/slipsim/train_command.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "tools/slipsim/sharded_options.h"

namespace slip::cli {

void AddTrainCommand(CLI::App& app, std::function<void(const TrainOptions&)> run) {
  auto o = std::make_shared<TrainOptions>();
  DpmTrainConfig& c = o->config;
  auto* cmd = app.add_subcommand("train", "Train the Deep Predictive Model on a collected dataset");
  cmd->add_option("--data", o->data, "Dataset file from `slipsim collect`")->required();
  cmd->add_option("--out", o->out,
                  "Model file to write (.pt, a LibTorch archive); the plain weight file that inference reads goes "
                  "next to it (.weights.json)")
      ->required();
  cmd->add_option_function<std::string>(
         "--input", [o](const std::string& name) { o->config.input = *DpmInputFromName(name); },
         "What the model reads of each tactile frame: patch_moments (the dynamic values and each pad's "
         "pressure-image moments, the default) or taxels (the paper's: the 56 taxels and the dynamic values)")
      ->check(CLI::IsMember({DpmInputName(DpmInput::kPatchMoments), DpmInputName(DpmInput::kTaxels)}))
      ->default_str(DpmInputName(c.input));
  cmd->add_option_function<double>(
         "--min-angle-deg", [o](double deg) { o->config.data.balance.min_angle = deg * M_PI / 180.0; },
         "Balancing drops the examples whose angle v[0] is below this (the paper's 13: its 10 deg slope); lower "
         "keeps the upright and early-slope frames [deg]")
      ->check(CLI::Range(-30.0, 90.0))
      ->default_str(fmt::format("{:g}", c.data.balance.min_angle * 180.0 / M_PI));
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
  cmd->add_option("--sweep", o->sweep,
                  "A hyper-parameter search: every combination of the file's values (YAML: hidden, dense1, dense2, "
                  "dropout, lr, batch, seed, epochs, patience -> lists); --out names its results (JSON), the models go "
                  "to OUT.models/; one at a time per process: mpirun -np N trains N at once");
  AddShardedRunOptions(cmd, o->run, 1);
  cmd->callback([o, run = std::move(run)] { run(*o); });
}

}  // namespace slip::cli

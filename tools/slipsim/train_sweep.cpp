#include "tools/slipsim/train_sweep.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "engine/config/yaml_document.h"
#include "engine/core/config_error.h"
#include "engine/scale/block_stage.h"
#include "engine/scale/file_digest.h"
#include "slip_build_info.h"
#include "tools/slipsim/progress_line.h"
#include "tools/slipsim/sharded_options.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr const char* kHint = "see `slipsim train --help` (--sweep)";

// one swept setting: its values and how a value lands in a configuration
struct Setting {
  std::string key;
  std::vector<nlohmann::json> values;
};

void Apply(DpmTrainConfig& c, const std::string& key, const YAML::Node& v, const std::string& file, nlohmann::json& out) {
  const ErrorSite site{file, v.Mark().line + 1, "key", key};
  auto integer = [&](int lo, int hi) {
    int x = 0;
    try {
      x = v.as<int>();
    } catch (const YAML::Exception&) {
      ThrowConfigError(site, "not a whole number", kHint);
    }
    if (x < lo || x > hi) ThrowConfigError(site, fmt::format("{} is outside {}..{}", x, lo, hi), kHint);
    out = x;
    return x;
  };
  auto real = [&](double lo, double hi) {
    double x = 0.0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      ThrowConfigError(site, "not a number", kHint);
    }
    if (!std::isfinite(x) || x < lo || x > hi) ThrowConfigError(site, fmt::format("{} is outside {}..{}", x, lo, hi), kHint);
    out = x;
    return x;
  };
  if (key == "hidden") c.architecture.lstm_hidden = integer(1, 1024);
  else if (key == "dense1") c.architecture.dense1 = integer(1, 4096);
  else if (key == "dense2") c.architecture.dense2 = integer(1, 4096);
  else if (key == "dropout") c.architecture.dropout = real(0.0, 0.9);
  else if (key == "lr") c.learning_rate = real(1e-6, 1.0);
  else if (key == "batch") c.batch_size = integer(1, 65536);
  else if (key == "seed") c.seed = static_cast<uint64_t>(integer(0, 1 << 30));
  else if (key == "epochs") c.max_epochs = integer(1, 10000);
  else if (key == "patience") c.patience = integer(1, 1000);
  else ThrowConfigError(site, "unknown setting (hidden, dense1, dense2, dropout, lr, batch, seed, epochs, patience)", kHint);
}

}  // namespace

std::vector<TrainSweepConfiguration> ReadTrainSweep(const std::string& path, const DpmTrainConfig& base) {
  const YAML::Node root = LoadYamlMap(path, "sweep file", kHint);
  std::vector<std::pair<std::string, YAML::Node>> settings;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node values = kv.second;
    const ErrorSite site{path, kv.first.Mark().line + 1, "key", key};
    if (!values.IsSequence() || values.size() == 0) ThrowConfigError(site, "expected a list of values", kHint);
    settings.emplace_back(key, values);
  }
  if (settings.empty()) throw ConfigError(path + ": the sweep lists no settings");
  std::vector<TrainSweepConfiguration> out{{base, nlohmann::json::object()}};
  for (const auto& [key, values] : settings) {
    std::vector<TrainSweepConfiguration> next;
    for (const TrainSweepConfiguration& c : out)
      for (const YAML::Node& v : values) {
        TrainSweepConfiguration n = c;
        nlohmann::json value;
        Apply(n.config, key, v, path, value);
        n.settings[key] = value;
        next.push_back(std::move(n));
      }
    out = std::move(next);
  }
  return out;
}

void RunTrainSweep(const TrainOptions& o, const SweepTrainer& train, const SweepSaver& save) {
  if (o.config.max_seconds > 0.0)
    throw ConfigError("train --sweep: --max-seconds would make the results depend on the machine: use --epochs");
  const std::vector<TrainSweepConfiguration> configs = ReadTrainSweep(o.sweep, o.config);
  scale::ProcessGroup& group = scale::ProcessGroup::World();
  CheckOutputWritable(o.out);
  const std::string models = o.out + ".models";
  const nlohmann::json fingerprint{{"command", "train --sweep"}, {"version", SLIP_VERSION},
                                   {"data_digest", scale::FileDigest(o.data)}, {"sweep_digest", scale::FileDigest(o.sweep)},
                                   {"base", {{"hidden", o.config.architecture.lstm_hidden}, {"dense1", o.config.architecture.dense1},
                                             {"dense2", o.config.architecture.dense2}, {"dropout", o.config.architecture.dropout},
                                             {"lr", o.config.learning_rate}, {"batch", o.config.batch_size},
                                             {"seed", o.config.seed}, {"data_seed", o.config.data.seed},
                                             {"epochs", o.config.max_epochs}, {"patience", o.config.patience},
                                             {"input", DpmInputName(o.config.input)},
                                             {"min_angle_rad", o.config.data.balance.min_angle}}},
                                   {"models", models}};
  scale::BlockDirectory dir(group, scale::BlockDirFor(o.run, o.out), fingerprint, scale::ModeOf(o.run));
  const scale::BlockPlan plan(static_cast<int>(configs.size()), o.run.block_size > 0 ? o.run.block_size : 1);
  scale::StageOptions stage;
  stage.threads = 1;  // LibTorch's random generator is one per process: one training at a time in each
  if (!o.run.blocks.empty()) stage.selected = scale::ParseBlockSelection(o.run.blocks, plan.blocks(), "--blocks");
  ProgressLine progress(PrintsSummary() && !o.quiet);
  if (PrintsSummary()) stage.progress = [&](int done, int total) { progress.Update("sweep", done, total); };
  if (group.rank() == 0) std::filesystem::create_directories(models);
  group.Barrier();
  const std::vector<nlohmann::json> results = scale::RunJsonStage(group, &dir, "sweep", plan, stage, [&](int i) {
    DpmTrainConfig c = configs[static_cast<size_t>(i)].config;
    c.threads = 1;  // one LibTorch thread: the same result whoever trains it
    const DpmTrainResult r = train(c);
    const std::string model = fmt::format("{}/config_{:04d}.pt", models, i);
    save(model, r);
    const DpmEpochReport& best = r.epochs[static_cast<size_t>(r.best_epoch - 1)];
    return nlohmann::json{{"index", i}, {"settings", configs[static_cast<size_t>(i)].settings},
                          {"best_epoch", r.best_epoch}, {"epochs", r.epochs.size()},
                          {"validation_loss", best.validation_loss},
                          {"validation_rmse_deg", best.validation_rmse * kRadToDeg}, {"model", model}};
  });
  progress.Finish();
  if (!PrintsSummary()) return;
  if (stage.selected) {
    fmt::print("the selected blocks of {} are computed (merge them with --merge)\n", dir.dir());
    return;
  }
  size_t best = 0;
  for (size_t i = 1; i < results.size(); ++i)
    if (results[i].at("validation_loss").get<double>() < results[best].at("validation_loss").get<double>()) best = i;
  const nlohmann::json doc{{"data", o.data}, {"sweep", o.sweep}, {"configurations", results}, {"best", best}};
  const std::string temp = dir.TempPath(o.out);
  {
    std::ofstream f(temp);
    f << doc.dump(1) << "\n";
    if (!f) throw ConfigError(temp + ": cannot write");
  }
  dir.Commit(temp, o.out);
  if (!o.run.keep_blocks) dir.Remove();
  if (o.json) {
    std::cout << doc.dump(1) << "\n";
    return;
  }
  for (const nlohmann::json& r : results)
    fmt::print("config {:>3} {:<50} best epoch {:>3}: validation loss {:.4f} (rmse {:.2f} deg)\n", r.at("index").get<int>(),
               r.at("settings").dump(), r.at("best_epoch").get<int>(), r.at("validation_loss").get<double>(),
               r.at("validation_rmse_deg").get<double>());
  fmt::print("best: config {} ({}) -> {}\n", best, results[best].at("settings").dump(), results[best].at("model").get<std::string>());
}

}  // namespace slip::cli

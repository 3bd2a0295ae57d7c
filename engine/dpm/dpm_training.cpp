#include "engine/dpm/dpm_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_forward.h"
#include "engine/dpm/dpm_weight_file.h"
#include "engine/dpm/dpm_torch_net.h"

namespace slip {
namespace {

// inputs [N, T, F] and normalized label targets [N, H] of a list of examples
void BuildTensors(const DpmWindowSet& set, const DpmNormalization& n, torch::Tensor& x, torch::Tensor& y) {
  const int64_t count = static_cast<int64_t>(set.size());
  const int features = set.features();
  x = torch::empty({count, kDpmWindow, features}, torch::kFloat32);
  y = torch::empty({count, kDpmHorizon}, torch::kFloat32);
  float* xp = x.data_ptr<float>();
  float* yp = y.data_ptr<float>();
  for (int64_t i = 0; i < count; ++i) {
    DpmWindowInput(set, static_cast<size_t>(i), n, xp + i * kDpmWindow * features);
    const double* targets = set.Labels(static_cast<size_t>(i));
    for (int k = 0; k < kDpmHorizon; ++k)
      yp[i * kDpmHorizon + k] = static_cast<float>((targets[k] - n.target_mean) / n.target_scale);
  }
}

// windows gathered for another input would be read as this model's features
void RequireSameInput(const DpmModel& model, const DpmWindowSet& windows, const char* who) {
  if (windows.input != model.input)
    throw std::invalid_argument(fmt::format("{}: windows of input {} for a model of input {}", who,
                                            DpmInputName(windows.input), DpmInputName(model.input)));
}

double Loss(DpmNet& net, const torch::Tensor& x, const torch::Tensor& y) {
  torch::NoGradGuard no_grad;
  net->eval();
  double sum = 0.0;
  const int64_t n = x.size(0);
  for (int64_t i = 0; i < n; i += 4096) {
    const int64_t e = std::min(n, i + 4096);
    sum += torch::mse_loss(net->forward(x.slice(0, i, e)), y.slice(0, i, e), torch::Reduction::Sum).item<double>();
  }
  return n > 0 ? sum / (static_cast<double>(n) * kDpmHorizon) : 0.0;
}

}  // namespace

double DpmEvaluateLoss(const DpmModel& model, const DpmWindowSet& windows, double* rmse) {
  RequireSameInput(model, windows, "DpmEvaluateLoss");
  DpmForward forward(model, 1);
  Eigen::MatrixXf window(model.features(), kDpmWindow);
  std::array<double, kDpmHorizon> pred{};
  double sum = 0.0;
  for (size_t w = 0; w < windows.size(); ++w) {
    DpmWindowInput(windows, w, model.normalization, window.data());
    forward.RunTrunk(window);
    forward.Deterministic(pred);
    const double* targets = windows.Labels(w);
    for (int k = 0; k < kDpmHorizon; ++k) sum += (pred[k] - targets[k]) * (pred[k] - targets[k]);
  }
  const double n = std::max<double>(1.0, static_cast<double>(windows.size()) * kDpmHorizon);
  if (rmse) *rmse = std::sqrt(sum / n);
  return sum / n / (model.normalization.target_scale * model.normalization.target_scale);
}

double DpmFitIntervalScale(const DpmModel& model, const DpmWindowSet& windows, int passes, uint64_t seed,
                           double* raw_coverage) {
  RequireSameInput(model, windows, "DpmFitIntervalScale");
  DpmForward forward(model, passes);
  Eigen::MatrixXf window(model.features(), kDpmWindow);
  DpmBelief b;
  std::vector<double> ratio;
  ratio.reserve(windows.size() * kDpmHorizon);
  for (size_t w = 0; w < windows.size(); ++w) {
    DpmWindowInput(windows, w, model.normalization, window.data());
    const double* label = windows.Labels(w);
    forward.RunTrunk(window);
    forward.MonteCarlo(passes, seed + w, b, 1.0);
    for (int k = 0; k < kDpmHorizon; ++k) {
      // how far out the label lies, in units of the raw half-interval on its side
      const double half = label[k] >= b.mean[k] ? b.upper95[k] - b.mean[k] : b.mean[k] - b.lower95[k];
      const double off = std::abs(label[k] - b.mean[k]);
      ratio.push_back(half > 1e-9 ? off / half : (off > 1e-9 ? 1e9 : 0.0));
    }
  }
  if (ratio.empty()) return 1.0;
  if (raw_coverage) {
    *raw_coverage = static_cast<double>(std::count_if(ratio.begin(), ratio.end(), [](double r) { return r <= 1.0; })) /
                    static_cast<double>(ratio.size());
  }
  const size_t q = std::min(ratio.size() - 1, static_cast<size_t>(std::ceil(0.95 * static_cast<double>(ratio.size()))) - 1);
  std::nth_element(ratio.begin(), ratio.begin() + static_cast<long>(q), ratio.end());
  return ratio[q];
}

DpmTrainResult TrainDpm(const DpmDataset& dataset, const DpmTrainConfig& c, const DpmTrainProgress& progress) {
  DpmInMemorySource source(dataset);
  return TrainDpm(source, c, progress);
}

DpmTrainResult TrainDpm(DpmDemoSource& source, const DpmTrainConfig& c, const DpmTrainProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  torch::set_num_threads(c.threads > 0 ? c.threads : std::max(1u, std::thread::hardware_concurrency()));
  torch::manual_seed(c.seed);

  // 1. examples from the index, split by demonstration; their windows read in one pass over the demos;
  // normalization from the training split
  const DpmDatasetIndex& index = source.index();
  DpmTrainResult result;
  result.data = PrepareDpmData(index, c.data);
  const DpmSplit& split = result.data.split;
  if (split.train.empty() || split.validation.empty())
    throw ConfigError(fmt::format("dataset: {} training and {} validation examples after balancing and split; "
                                  "collect more demonstrations",
                                  split.train.size(), split.validation.size()));
  std::vector<DpmWindowSet> sets = DpmGatherWindows(source, {&split.train, &split.validation}, c.input, DpmGatherTargets::kLabels);
  DpmModel& model = result.model;
  model.input = c.input;
  model.architecture = c.architecture;
  model.frame_rate_hz = index.frame_rate_hz;
  model.normalization = DpmComputeNormalization(sets[0]);
  torch::Tensor xt, yt, xv, yv;
  BuildTensors(sets[0], model.normalization, xt, yt);
  BuildTensors(sets[1], model.normalization, xv, yv);
  sets[0] = DpmWindowSet{};   // the tensors hold the training examples from here on
  const DpmWindowSet& validation = sets[1];
  result.data_seconds = elapsed();

  // 2. Adam on minibatches, early stopping on the validation loss
  DpmNet net(c.architecture, DpmFeatureCount(c.input));
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(c.learning_rate));
  const int64_t n = xt.size(0);
  const int batches = static_cast<int>((n + c.batch_size - 1) / c.batch_size);
  double best = std::numeric_limits<double>::infinity();
  std::vector<torch::Tensor> best_params;
  int since_best = 0;
  for (int epoch = 1; epoch <= c.max_epochs; ++epoch) {
    const double epoch_start = elapsed();
    net->train();
    const torch::Tensor order = torch::randperm(n, torch::kLong);
    DpmEpochReport rep;
    rep.epoch = epoch;
    rep.epochs = c.max_epochs;
    double sum = 0.0;
    for (int b = 0; b < batches; ++b) {
      const torch::Tensor idx = order.slice(0, int64_t{b} * c.batch_size, std::min(n, int64_t{b + 1} * c.batch_size));
      optimizer.zero_grad();
      const torch::Tensor loss = torch::mse_loss(net->forward(xt.index_select(0, idx)), yt.index_select(0, idx));
      loss.backward();
      optimizer.step();
      sum += loss.item<double>() * static_cast<double>(idx.size(0));
      rep.train_loss = sum / static_cast<double>(std::min(n, int64_t{b + 1} * c.batch_size));
      rep.seconds = elapsed();
      if (progress && b + 1 < batches) progress(rep, b + 1, batches);
    }
    rep.validation_loss = Loss(net, xv, yv);
    rep.validation_rmse = std::sqrt(rep.validation_loss) * model.normalization.target_scale;
    rep.best = rep.validation_loss < best;
    rep.seconds = elapsed();
    rep.epoch_seconds = rep.seconds - epoch_start;
    if (rep.best) {
      best = rep.validation_loss;
      result.best_epoch = epoch;
      since_best = 0;
      best_params.clear();
      for (const torch::Tensor& p : net->parameters()) best_params.push_back(p.detach().clone());
    } else {
      ++since_best;
    }
    result.epochs.push_back(rep);
    if (progress) progress(rep, batches, batches);
    if (since_best >= c.patience) break;
    if (c.max_seconds > 0.0 && rep.seconds >= c.max_seconds) break;
  }

  // 3. the best weights into the model, with the record of how it was trained
  {
    torch::NoGradGuard no_grad;
    auto params = net->parameters();
    for (size_t k = 0; k < params.size(); ++k) params[k].copy_(best_params[k]);
  }
  ExportDpmWeights(net, model);
  double raw_coverage = 0.0;
  model.interval_scale =
      DpmFitIntervalScale(model, validation, c.calibration_passes, c.seed, &raw_coverage);
  const DpmEpochReport& b = result.epochs[result.best_epoch - 1];
  double epoch_sum = 0.0;
  for (const DpmEpochReport& e : result.epochs) epoch_sum += e.epoch_seconds;
  nlohmann::json training{{"data_seed", c.data.seed},
                          {"train_share", c.data.split.train},
                          {"validation_share", c.data.split.validation},
                          {"balance",
                           {{"min_angle_rad", c.data.balance.min_angle},
                            {"max_angle_rad", c.data.balance.max_angle},
                            {"bin_width_rad", c.data.balance.bin_width},
                            {"cap_per_bin", c.data.balance.cap_per_bin}}},
                          {"dataset_demos", index.demos.size()},
                          {"dataset_collect_seed", index.collect_seed},
                          {"windows", result.data.windows},
                          {"balanced", result.data.balanced.size()},
                          {"train_examples", split.train.size()},
                          {"validation_examples", split.validation.size()},
                          {"test_examples", split.test.size()},
                          {"train_demos", split.train_demos},
                          {"validation_demos", split.validation_demos},
                          {"test_demos", split.test_demos},
                          {"learning_rate", c.learning_rate},
                          {"batch_size", c.batch_size},
                          {"seed", c.seed},
                          {"epochs_run", result.epochs.size()},
                          {"best_epoch", result.best_epoch},
                          {"best_validation_loss", b.validation_loss},
                          {"best_validation_rmse_rad", b.validation_rmse},
                          {"interval_scale", model.interval_scale},
                          {"validation_coverage95_raw", raw_coverage},
                          {"data_seconds", result.data_seconds},
                          {"seconds_per_epoch", epoch_sum / static_cast<double>(result.epochs.size())},
                          {"seconds", elapsed()}};
  model.metadata_json = nlohmann::json{{"training", training}}.dump();
  model.metadata_json = DpmModelMetadata(model);
  return result;
}

}  // namespace slip

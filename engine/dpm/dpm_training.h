#pragma once
// Training the DPM (README "The paper's numbers", Model): Adam (lr 1e-3), mean squared error on normalized label
// angles, early stopping on the validation loss (the best epoch's weights are kept).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/dpm/dpm_model.h"
#include "engine/dpm/dpm_dataset_index.h"
#include "engine/dpm/dpm_samples.h"
#include "engine/dpm/dpm_window_set.h"

namespace slip {

struct DpmTrainConfig {
  DpmInput input = DpmInput::kPatchMoments;  // what the model reads of each frame (kTaxels: the paper's)
  DpmArchitecture architecture;
  DpmDataConfig data;
  double learning_rate = 1e-3;     // Adam
  int batch_size = 128;
  int max_epochs = 80;
  int patience = 10;               // epochs without a better validation loss before stopping
  double max_seconds = 0.0;        // stop after this much training time (0 = no limit) [s]
  uint64_t seed = 1;               // weight init and batch order
  int threads = 0;                 // LibTorch intra-op threads (0 = all cores)
  int calibration_passes = 200;    // MC passes per validation window for the interval calibration
};

struct DpmEpochReport {
  int epoch = 0;                   // 1-based
  int epochs = 0;                  // max_epochs
  double train_loss = 0.0;         // MSE, normalized units (dropout on)
  double validation_loss = 0.0;    // MSE, normalized units (dropout off)
  double validation_rmse = 0.0;    // [rad] over all 20 steps
  bool best = false;
  double seconds = 0.0;            // since training started [s]
  double epoch_seconds = 0.0;      // this epoch's own time (batches and validation) [s]
};

struct DpmTrainResult {
  DpmModel model;                  // the best epoch's weights, normalization, metadata (incl. "training")
  std::vector<DpmEpochReport> epochs;
  int best_epoch = 0;
  DpmPreparedData data;
  double data_seconds = 0.0;       // selecting the examples and reading their windows [s]
};

using DpmTrainProgress = std::function<void(const DpmEpochReport&, int, int)>;

/// Trains from a source (a file's DpmDatasetReader streams it): the examples are chosen from the index,
/// then only their windows are read (DpmGatherWindows), so memory follows the example count, not the
/// file. `progress(report, batch, batches)`: called after each batch (report = the epoch so far) and after
/// each epoch (batch == batches). Throws ConfigError when the dataset has no training or validation example.
DpmTrainResult TrainDpm(DpmDemoSource& source, const DpmTrainConfig& config, const DpmTrainProgress& progress = {});
/// The same for a dataset in memory (bit for bit the same result as its file through the reader).
DpmTrainResult TrainDpm(const DpmDataset& dataset, const DpmTrainConfig& config, const DpmTrainProgress& progress = {});

/// The factor that widens the raw MC 95 % intervals about their mean so that 95 % of the label angles
/// of `windows` (all steps) fall inside (split-conformal calibration on the validation split).
/// `raw_coverage` (optional): the share inside the raw intervals.
double DpmFitIntervalScale(const DpmModel& model, const DpmWindowSet& windows, int passes, uint64_t seed,
                           double* raw_coverage = nullptr);

/// Mean squared error of `model` (dropout off) on `windows`, normalized units, and RMSE [rad].
double DpmEvaluateLoss(const DpmModel& model, const DpmWindowSet& windows, double* rmse = nullptr);

}  // namespace slip

#pragma once
// Training examples from demonstrations (README "The paper's numbers", Data): windows of the past kDpmWindow frames
// -> the label angles of the next kDpmHorizon frames, never crossing a demonstration; balancing by 1 deg
// bins; a 70/20/10 split by demonstration; normalization statistics from the training split only.

#include <cstdint>
#include <vector>

#include "engine/dpm/dpm_dataset_file.h"
#include "engine/dpm/dpm_dataset_index.h"
#include "engine/dpm/dpm_model.h"

namespace slip {

/// One example: input frames t-4..t of demo `demo`, targets v[k] = label angle at frame t + k, k = 0..19.
struct DpmSample {
  int demo = 0;
  int t = 0;
  bool operator==(const DpmSample& o) const { return demo == o.demo && t == o.t; }
};

struct DpmBalanceConfig {
  double min_angle = 13.0 * M_PI / 180.0;   // drop examples whose v[0] is below this [rad]
  double max_angle = M_PI;                   // and at or above this [rad]
  double bin_width = M_PI / 180.0;           // [rad]
  int cap_per_bin = 200;                     // examples kept per bin at most (seeded choice)
};

struct DpmSplitConfig {
  double train = 0.7, validation = 0.2;      // shares of the demonstrations (test: the rest)
};

struct DpmSplit {
  std::vector<int> train_demos, validation_demos, test_demos;  // demo indices, ascending
  std::vector<DpmSample> train, validation, test;             // examples of those demos
};

/// Every window of every demonstration: t from kDpmWindow - 1 to frames - kDpmHorizon (inclusive).
std::vector<DpmSample> DpmAllWindows(const DpmDataset& dataset);
/// How many windows DpmAllWindows would list, from the index alone.
int64_t DpmCountWindows(const DpmDatasetIndex& index);

/// Drops examples outside [min_angle, max_angle) by v[0] (the label at t) and keeps at most
/// cap_per_bin per bin, chosen with `seed` (each full bin shuffled with one generator, bins in ascending
/// order, its first cap_per_bin kept). The result is sorted by (demo, t).
std::vector<DpmSample> DpmBalance(const DpmDataset& dataset, const std::vector<DpmSample>& samples,
                                  const DpmBalanceConfig& config, uint64_t seed);
/// The same for every window of the index (= DpmBalance of DpmAllWindows) without listing the windows:
/// memory is 4 bytes per window of the largest bin, not 8 bytes per window.
std::vector<DpmSample> DpmBalanceAllWindows(const DpmDatasetIndex& index, const DpmBalanceConfig& config,
                                            uint64_t seed);

/// Assigns whole demonstrations to train / validation / test (seeded shuffle per object, so each
/// split holds both objects in proportion), then the examples follow their demonstration.
DpmSplit DpmSplitByDemo(const DpmDataset& dataset, const std::vector<DpmSample>& samples,
                        const DpmSplitConfig& config, uint64_t seed);
DpmSplit DpmSplitByDemo(const DpmDatasetIndex& index, const std::vector<DpmSample>& samples,
                        const DpmSplitConfig& config, uint64_t seed);

// The in-memory path below (a DpmDataset loaded whole: the feature table, its normalization, window inputs
// and targets) is what the tests hold the streaming path of dpm_window_set.h to; no command uses it any more.

/// Per-frame features (DpmFrameFeatures against each demo's baseline), computed once per dataset.
class DpmFeatureTable {
 public:
  DpmFeatureTable(const DpmDataset& dataset, DpmInput input);
  DpmInput input() const { return input_; }
  int features() const { return DpmFeatureCount(input_); }
  const float* Frame(int demo, int t) const {
    return &features_[demo][static_cast<size_t>(t) * static_cast<size_t>(features())];
  }

 private:
  DpmInput input_;
  std::vector<std::vector<float>> features_;
};

/// Mean and standard deviation (floored at DpmFeatureScaleFloor / 1e-3 rad) of the inputs and targets of `train`.
DpmNormalization DpmComputeNormalization(const DpmDataset& dataset, const DpmFeatureTable& features,
                                         const std::vector<DpmSample>& train);

/// One frame's features normalized: out[f] = (features[f] - mean[f]) / scale[f], f < n.input_mean.size().
void DpmNormalizeFrame(const float* features, const DpmNormalization& n, float* out);

/// The normalized input of one example, frame-major: out[t * features + f], kDpmWindow frames.
void DpmWindowInput(const DpmFeatureTable& features, const DpmSample& sample, const DpmNormalization& n, float* out);

/// The targets of one example [rad]: label (training) or true angle (evaluation), k = 0..kDpmHorizon-1.
void DpmWindowTargets(const DpmDataset& dataset, const DpmSample& sample, bool true_angle, double* out);

/// The examples of a dataset as training and analysis both build them (same seeds -> same split).
struct DpmPreparedData {
  int64_t windows = 0;             // every valid window before balancing
  std::vector<DpmSample> balanced; // after balancing
  DpmSplit split;
};

struct DpmDataConfig {
  DpmBalanceConfig balance;
  DpmSplitConfig split;
  uint64_t seed = 1;               // balancing and split
};

/// From the index alone (a file's DpmDatasetReader); the dataset overload gives the same result.
DpmPreparedData PrepareDpmData(const DpmDatasetIndex& index, const DpmDataConfig& config);
DpmPreparedData PrepareDpmData(const DpmDataset& dataset, const DpmDataConfig& config);

}  // namespace slip

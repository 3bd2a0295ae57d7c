#pragma once
// The examples a training run uses, gathered from a DpmDemoSource in one pass over the demos (each demo
// read once, only those holding an example): per example its raw input window and its label targets.
// Its size follows the example count (at most cap_per_bin per 1 deg bin after balancing, about 33,000
// at the defaults, ~1.3 kB each), not the dataset's size.

#include <cstddef>
#include <vector>

#include "engine/dpm/dpm_dataset_index.h"
#include "engine/dpm/dpm_samples.h"

namespace slip {

/// Which targets DpmGatherWindows keeps: the labels (training), or the true angles too (analysis).
enum class DpmGatherTargets { kLabels, kLabelsAndTruth };

struct DpmWindowSet {
  DpmInput input = DpmInput::kTaxels;
  std::vector<DpmSample> samples;
  std::vector<float> inputs;     // [samples, kDpmWindow, features()] DpmFrameFeatures, not normalized
  std::vector<double> labels;    // [samples, kDpmHorizon] label angles of frames t..t+19 [rad]
  std::vector<double> truths;    // [samples, kDpmHorizon] true angles of frames t..t+19 [rad] (kLabelsAndTruth)

  size_t size() const { return samples.size(); }
  int features() const { return DpmFeatureCount(input); }
  /// Frame k (0 = t-4) of example i.
  const float* Frame(size_t i, int k) const {
    return &inputs[(i * kDpmWindow + static_cast<size_t>(k)) * static_cast<size_t>(features())];
  }
  const double* Labels(size_t i) const { return &labels[i * kDpmHorizon]; }
  const double* Truths(size_t i) const { return &truths[i * kDpmHorizon]; }
};

/// One window set per list, in the lists' order, with `input`'s features and `targets`; every demo is
/// read at most once (ascending).
std::vector<DpmWindowSet> DpmGatherWindows(DpmDemoSource& source, const std::vector<const std::vector<DpmSample>*>& lists,
                                           DpmInput input, DpmGatherTargets targets);

/// Mean and standard deviation (floored at DpmFeatureScaleFloor / 1e-3 rad) of the inputs and targets of `train`
/// (the same sums in the same order as the feature-table overload in dpm_samples.h).
DpmNormalization DpmComputeNormalization(const DpmWindowSet& train);

/// The normalized input of example i, frame-major: out[t * features + f].
void DpmWindowInput(const DpmWindowSet& set, size_t i, const DpmNormalization& n, float* out);

}  // namespace slip

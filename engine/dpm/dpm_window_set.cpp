#include "engine/dpm/dpm_window_set.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <tuple>

#include "engine/core/config_error.h"

namespace slip {

std::vector<DpmWindowSet> DpmGatherWindows(DpmDemoSource& source, const std::vector<const std::vector<DpmSample>*>& lists,
                                           DpmInput input, DpmGatherTargets targets) {
  const bool truth = targets == DpmGatherTargets::kLabelsAndTruth;
  const size_t features = static_cast<size_t>(DpmFeatureCount(input));
  const DpmDatasetIndex& index = source.index();
  std::vector<DpmWindowSet> sets(lists.size());
  // (demo, list, position) of every example, so that each demo is read once
  std::vector<std::tuple<int, size_t, size_t>> order;
  for (size_t l = 0; l < lists.size(); ++l) {
    const std::vector<DpmSample>& list = *lists[l];
    sets[l].input = input;
    sets[l].samples = list;
    sets[l].inputs.resize(list.size() * kDpmWindow * features);
    sets[l].labels.resize(list.size() * kDpmHorizon);
    if (truth) sets[l].truths.resize(list.size() * kDpmHorizon);
    for (size_t i = 0; i < list.size(); ++i) {
      const DpmSample& s = list[i];
      if (s.demo < 0 || s.demo >= static_cast<int>(index.demos.size()) || s.t < kDpmWindow - 1 ||
          s.t + kDpmHorizon > index.demos[s.demo].frames())
        throw ConfigError(fmt::format("dataset: example (demo {}, t {}) lies outside the dataset", s.demo, s.t));
      order.emplace_back(s.demo, l, i);
    }
  }
  std::sort(order.begin(), order.end());
  int loaded = -1;
  const DpmDemonstration* demo = nullptr;
  TactileFrame baseline;
  for (const auto& [d, l, i] : order) {
    if (d != loaded) {
      demo = &source.Demo(d);
      baseline = demo->BaselineFrame();
      loaded = d;
      if (demo->frames() != index.demos[d].frames())
        throw ConfigError(fmt::format("dataset: demo {} has {} frames, its index {}", d, demo->frames(),
                                      index.demos[d].frames()));
    }
    DpmWindowSet& set = sets[l];
    const int t = set.samples[i].t;
    for (int k = 0; k < kDpmWindow; ++k)
      DpmFrameFeatures(input, demo->Frame(t - kDpmWindow + 1 + k), baseline,
                       &set.inputs[(i * kDpmWindow + static_cast<size_t>(k)) * features]);
    std::copy_n(demo->label_angle.begin() + t, kDpmHorizon, set.labels.begin() + static_cast<long>(i * kDpmHorizon));
    if (truth)
      std::copy_n(demo->true_angle.begin() + t, kDpmHorizon, set.truths.begin() + static_cast<long>(i * kDpmHorizon));
  }
  return sets;
}

DpmNormalization DpmComputeNormalization(const DpmWindowSet& train) {
  // means and variances over every input frame and every target of the training examples
  const int features = train.features();
  std::vector<double> sum(static_cast<size_t>(features)), sum2(static_cast<size_t>(features));
  double tsum = 0.0, tsum2 = 0.0;
  size_t frames = 0, targets = 0;
  for (size_t s = 0; s < train.size(); ++s) {
    for (int k = 0; k < kDpmWindow; ++k) {
      const float* f = train.Frame(s, k);
      for (int i = 0; i < features; ++i) {
        sum[i] += f[i];
        sum2[i] += static_cast<double>(f[i]) * f[i];
      }
      ++frames;
    }
    const double* label = train.Labels(s);
    for (int k = 0; k < kDpmHorizon; ++k) {
      tsum += label[k];
      tsum2 += label[k] * label[k];
      ++targets;
    }
  }
  DpmNormalization n;
  n.input_mean.resize(static_cast<size_t>(features));
  n.input_scale.resize(static_cast<size_t>(features));
  const double nf = static_cast<double>(std::max<size_t>(frames, 1));
  const double nt = static_cast<double>(std::max<size_t>(targets, 1));
  for (int i = 0; i < features; ++i) {
    n.input_mean[i] = sum[i] / nf;
    const double variance = std::max(0.0, sum2[i] / nf - n.input_mean[i] * n.input_mean[i]);
    n.input_scale[i] = std::max(DpmFeatureScaleFloor(train.input, i), std::sqrt(variance));
  }
  n.target_mean = tsum / nt;
  n.target_scale = std::max(1e-3, std::sqrt(std::max(0.0, tsum2 / nt - n.target_mean * n.target_mean)));
  return n;
}

void DpmWindowInput(const DpmWindowSet& set, size_t i, const DpmNormalization& n, float* out) {
  const int features = set.features();
  for (int k = 0; k < kDpmWindow; ++k) DpmNormalizeFrame(set.Frame(i, k), n, out + k * features);
}

}  // namespace slip

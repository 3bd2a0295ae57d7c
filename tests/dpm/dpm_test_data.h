#pragma once
// Synthetic datasets and random-weight models for the DPM tests (no simulation).

#include <cmath>
#include <random>

#include "engine/dpm/dpm_dataset_file.h"
#include "engine/dpm/dpm_model.h"
#include "engine/dpm/dpm_torch_net.h"

namespace slip::testing {

/// A demo of `frames` frames whose label angle ramps from `from` to `to` [rad] (true = label + 0.01 rad).
inline DpmDemonstration RampDemo(const std::string& object, int frames, double from, double to, uint64_t seed) {
  DpmDemonstration d;
  d.object = object;
  d.seed = seed;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 5.0);
  for (int i = 0; i < kFrameTaxels; ++i) d.baseline[i] = static_cast<uint16_t>(1000 + i);
  for (int t = 0; t < frames; ++t) {
    const double a = from + (to - from) * t / std::max(1, frames - 1);
    std::array<uint16_t, kFrameTaxels> s{};
    for (int i = 0; i < kFrameTaxels; ++i)
      s[i] = static_cast<uint16_t>(1000 + i + 20.0 * std::cos(a + 0.3 * i) + 20.0 + noise(rng));
    d.static_frames.push_back(s);
    d.dynamic_frames.push_back({static_cast<int16_t>(100 * std::sin(a)), static_cast<int16_t>(-50 * std::sin(a))});
    d.label_angle.push_back(a);
    d.true_angle.push_back(a + 0.01);
    d.time.push_back(0.01 * (t + 1));
  }
  return d;
}

/// A model with LibTorch's random initialization and a plausible normalization.
inline DpmModel RandomModel(const DpmArchitecture& arch, uint64_t seed = 3, DpmInput input = DpmInput::kTaxels) {
  torch::manual_seed(seed);
  DpmNet net(arch, DpmFeatureCount(input));
  DpmModel m;
  m.input = input;
  m.architecture = arch;
  m.normalization.input_mean.resize(static_cast<size_t>(m.features()));
  m.normalization.input_scale.resize(static_cast<size_t>(m.features()));
  for (int i = 0; i < m.features(); ++i) {
    m.normalization.input_mean[i] = 10.0 + i;
    m.normalization.input_scale[i] = 5.0 + 0.1 * i;
  }
  m.normalization.target_mean = 1.2;
  m.normalization.target_scale = 0.7;
  ExportDpmWeights(net, m);
  return m;
}

}  // namespace slip::testing

#pragma once
// DPM models for controller tests, built in memory through the DPM module's model struct (no file,
// no training): seeded random weights (exercise the code paths: allocation, determinism), or zero
// weights with output biases so v[k] = 0.5 + 0.05 k rad whatever the frames (decision tests).

#include <memory>
#include <random>
#include <string>

#include "controllers/dpm_stopper/dpm_model_cache.h"
#include "engine/dpm/dpm_model.h"

namespace slip::testing {

inline std::shared_ptr<DpmModel> MakeRandomDpmModel(unsigned seed) {
  auto m = std::make_shared<DpmModel>();
  m->architecture.lstm_hidden = 8;
  m->architecture.dense1 = 16;
  m->architecture.dense2 = 8;
  std::mt19937 rng(seed);
  std::normal_distribution<float> w(0.0f, 0.3f);
  auto fill = [&](auto& x) { x = x.unaryExpr([&](float) { return w(rng); }); };
  const int h = m->architecture.lstm_hidden;
  for (int layer = 0; layer < 2; ++layer) {
    DpmLstmWeights l;
    l.w_ih.resize(4 * h, layer == 0 ? m->features() : h);
    l.w_hh.resize(4 * h, h);
    l.b.resize(4 * h);
    fill(l.w_ih);
    fill(l.w_hh);
    fill(l.b);
    m->lstm.push_back(l);
  }
  const int sizes[4] = {h * kDpmWindow, m->architecture.dense1, m->architecture.dense2, kDpmHorizon};
  for (int k = 0; k < 3; ++k) {
    m->dense[k].w.resize(sizes[k + 1], sizes[k]);
    m->dense[k].b.resize(sizes[k + 1]);
    fill(m->dense[k].w);
    fill(m->dense[k].b);
  }
  m->normalization.input_mean.assign(static_cast<size_t>(m->features()), 0.0);
  m->normalization.input_scale.assign(static_cast<size_t>(m->features()), 100.0);
  m->normalization.target_mean = 1.5;   // [rad]
  m->normalization.target_scale = 0.5;  // [rad]
  return m;
}

inline std::shared_ptr<const DpmModel> MakeRampDpmModel() {
  auto m = MakeRandomDpmModel(3);
  for (auto& d : m->dense) d.w.setZero();
  for (int k = 0; k < kDpmHorizon; ++k) m->dense[2].b[k] = static_cast<float>(0.05 * k);
  m->normalization.target_mean = 0.5;
  m->normalization.target_scale = 1.0;
  return m;
}

/// Registers a random model under `name` (model=NAME); returns `name`.
inline std::string RegisterRandomDpmModel(const std::string& name = "memory:random_dpm") {
  RegisterDpmModel(name, MakeRandomDpmModel(7));
  return name;
}

}  // namespace slip::testing

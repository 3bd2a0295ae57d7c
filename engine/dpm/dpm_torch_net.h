#pragma once
// The DPM network as a LibTorch module, for training and the naive comparison. Internal to slip_dpm
// (and its tests): LibTorch types stay out of every other header.

#include <torch/torch.h>

#include "engine/dpm/dpm_model.h"

namespace slip {

/// x [B, kDpmWindow, features] (normalized) -> y [B, kDpmHorizon] (normalized):
/// LSTM(2 layers, batch_first) -> flatten -> dense1 + ReLU -> dropout -> dense2 + ReLU -> dropout -> dense3.
class DpmNetImpl : public torch::nn::Module {
 public:
  DpmNetImpl(const DpmArchitecture& a, int features);
  torch::Tensor forward(const torch::Tensor& x);
  const DpmArchitecture& architecture() const { return arch_; }

  torch::nn::LSTM lstm{nullptr};
  torch::nn::Linear dense1{nullptr}, dense2{nullptr}, dense3{nullptr};
  torch::nn::Dropout dropout{nullptr};

 private:
  DpmArchitecture arch_;
};
TORCH_MODULE(DpmNet);

/// The module's weights as the Eigen model (architecture, normalization, rate filled in by the caller).
void ExportDpmWeights(DpmNet& net, DpmModel& model);
/// A module holding the Eigen model's weights.
DpmNet MakeDpmNet(const DpmModel& model);

}  // namespace slip

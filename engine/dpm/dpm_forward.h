#pragma once
// The trained network's forward pass in Eigen (float), with every buffer allocated in the constructor:
// the LSTM trunk and the first dense layer run once per window; the dropout head runs once
// (deterministic) or N times with independent dropout masks (MC belief).

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "engine/dpm/dpm_model.h"

namespace slip {

class DpmForward {
 public:
  /// `max_passes`: the most MC passes one call may ask for (buffer size).
  DpmForward(const DpmModel& model, int max_passes);

  /// Runs the trunk (2 LSTM layers, flatten, dense1 + ReLU) on one normalized window, column t =
  /// frame t (oldest first): [model.features(), kDpmWindow].
  void RunTrunk(const Eigen::Ref<const Eigen::MatrixXf>& window) noexcept;
  /// The same from the first layer's input projections W_ih x_t + b, [4 hidden, kDpmWindow] (a streaming
  /// caller computes each frame's projection once, when the frame arrives).
  void RunTrunkProjected(const Eigen::Ref<const Eigen::MatrixXf>& projections) noexcept;
  /// The head with dropout off: normalized outputs -> angles [rad].
  void Deterministic(std::array<double, kDpmHorizon>& angles) noexcept;
  /// `passes` stochastic passes of the head (clamped to 1..max_passes); fills `belief` [rad].
  /// The passes' angles stay readable in samples() (column n = pass n) until the next call.
  /// `interval_scale` < 0: the model's (DpmModel::interval_scale); 1 = the raw quantiles.
  void MonteCarlo(int passes, uint64_t seed, DpmBelief& belief, double interval_scale = -1.0) noexcept;

  /// [rad] kDpmHorizon x passes of the latest MonteCarlo call.
  const Eigen::MatrixXf& samples() const noexcept { return samples_; }
  int last_passes() const noexcept { return last_passes_; }
  int max_passes() const noexcept { return max_passes_; }

 private:
  void Lstm(int layer, const Eigen::Ref<const Eigen::MatrixXf>& in) noexcept;
  void Recur(int layer) noexcept;   // the recurrence over gates_x_
  void Finish() noexcept;           // layer 1, flatten, dense1
  static void InsertSmallest(float* buffer, int filled, int capacity, float v) noexcept;

  const DpmModel& model_;
  int max_passes_;
  int last_passes_ = 0;
  int hidden_;
  Eigen::MatrixXf gates_x_;          // [4H, T] input projections of one layer
  Eigen::VectorXf gates_, h_, c_;    // [4H], [H], [H]
  Eigen::MatrixXf seq_[2];           // [H, T] outputs of each LSTM layer
  Eigen::VectorXf a1_;               // [dense1] after ReLU, before dropout
  Eigen::VectorXf a2_, y_;           // deterministic head
  Eigen::MatrixXf head_cols_;        // [dense2, dense1] s a1_j W2[:, j] of the active units j
  Eigen::VectorXf head_base_;        // [dense2] b2 + the sum of those columns
  Eigen::MatrixXf z2n_, yn_;         // MC head, one column per pass (chunked)
  Eigen::MatrixXf samples_;          // [kDpmHorizon, max_passes] [rad]
  Eigen::MatrixXf low_, high_;       // per step: the smallest / largest (negated) few passes, sorted
  std::array<double, kDpmHorizon> sum_{}, sum2_{};
};

}  // namespace slip

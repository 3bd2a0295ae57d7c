#pragma once
// Streaming inference of the Deep Predictive Model for a controller: a loaded model file and a
// predictor that keeps the window of the past kDpmWindow tactile frames and predicts the object's
// in-hand angle for the next kDpmHorizon frames, deterministically (dropout off) or as an MC-dropout
// belief. The forward pass is an allocation-free Eigen implementation of the trained network; the
// MC belief runs the LSTM trunk once and only the dropout head N times.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/core/tactile_frame.h"

namespace slip {

constexpr int kDpmWindow = 5;    // past frames in one input
constexpr int kDpmHorizon = 20;  // predicted steps (10 ms each at 100 Hz)

/// Per horizon step, [rad]: mean and standard deviation of the MC passes and the empirical 95 %
/// interval (2.5 % and 97.5 % quantiles of the passes).
struct DpmBelief {
  std::array<double, kDpmHorizon> mean{}, sigma{}, lower95{}, upper95{};
};

class DpmModel;  // a loaded, immutable model (weights, normalization, metadata): LoadDpmModel, dpm_weight_file.h

/// Streaming inference for a controller: all buffers allocated in the constructor; Push/Predict/Belief
/// never allocate, block or throw.
/// Angles: relative to the gripper about the grasp axis, 0 = upright, positive in the slip direction
/// (as SlipSample::angle / label_angle).
class DpmPredictor {
 public:
  explicit DpmPredictor(std::shared_ptr<const DpmModel> model);
  ~DpmPredictor();
  DpmPredictor(const DpmPredictor&) = delete;
  DpmPredictor& operator=(const DpmPredictor&) = delete;

  /// Clears the window. `baseline`: a frame with the gripper open (no contact); the model's features are
  /// computed from the counts above it.
  void Reset(const TactileFrame& baseline);
  void Push(const TactileFrame& frame) noexcept;   // one frame at the model's frame rate
  bool Ready() const noexcept;                     // kDpmWindow frames pushed since Reset
  const std::array<double, kDpmHorizon>& Predict() noexcept;      // [rad] v[0..19], dropout off
  const DpmBelief& Belief(int passes, uint64_t seed) noexcept;    // MC dropout, trunk once, head N times
  double frame_rate_hz() const noexcept;           // [Hz]

  /// The most passes Belief accepts (larger requests are clamped; buffers are sized for it).
  static constexpr int kMaxPasses = 1000;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace slip

#pragma once
// The in-hand angle a dynamic controller acts on: the DPM's prediction from the tactile stream (the
// paper's way), or the oracle channel for a ground-truth baseline (then the controller says it reads
// the oracle). Angles: the object's rotation in the gripper about the grasp axis since the grasp [rad],
// i.e. the DPM's output less the 10 deg initial slope of its training convention.

#include <array>
#include <memory>
#include <string>

#include "controllers/common/median_window.h"
#include "engine/core/controller.h"
#include "engine/core/controller_params.h"
#include "engine/core/observation.h"

namespace slip {

class DpmPredictor;

struct InHandEstimatorConfig {
  bool oracle = false;                         // ground truth instead of the DPM (a baseline)
  std::string model;                           // DPM model file or registered name (required unless oracle)
  double convention_slope = 10.0 * M_PI / 180.0;  // [rad] the training data's initial slope
  int lookahead = 5;                           // prediction step the controller decides on [0..19]
  int median_frames = 5;                       // decisions use the median of the last this many frames
                                               // (default 1 for the oracle)
  bool force_normalize = true;                 // scale each pad's counts to the grip the DPM was trained at
};

/// Reads `estimator` (dpm | oracle), `model`, `lookahead`, `median_frames`, `force_normalize` and
/// `convention_slope_deg`; throws
/// ConfigError naming `controller` when the DPM has no model file.
InHandEstimatorConfig InHandEstimatorFromParams(const ControllerParams& params, const std::string& controller);

class InHandEstimator {
 public:
  /// Loads the model (DPM): may throw ConfigError("<file>: <problem>").
  explicit InHandEstimator(const InHandEstimatorConfig& config);
  ~InHandEstimator();
  InHandEstimator(const InHandEstimator&) = delete;
  InHandEstimator& operator=(const InHandEstimator&) = delete;

  bool oracle() const { return config_.oracle; }
  const InHandEstimatorConfig& config() const { return config_; }

  /// Starts a new episode: the DPM's window is cleared and its baseline is the open-gripper frame.
  void Reset(const Observation& first);
  /// Feeds a fresh tactile frame to the DPM (or the oracle's angle); allocation-free.
  void Update(const Observation& obs) noexcept;
  bool Ready() const noexcept { return ready_; }
  /// The grip is the one the DPM was trained at (the grid-searched opening, just validated): from now on
  /// each pad's counts above baseline are scaled to the sum it has now, so a tighter or looser grip
  /// changes the pattern's scale only, not what the DPM reads (the static taxels are linear in force).
  void LockForceReference() noexcept;
  /// [rad] in-hand angle now (median of the latest frames' first prediction step).
  double Current() const noexcept { return current_; }
  /// [rad] in-hand angle at the decision step `lookahead` (median over the latest frames).
  double Ahead() const noexcept { return ahead_; }
  /// [rad] in-hand angle for the next kPredictionHorizon frames (the latest frame's, unfiltered).
  const std::array<double, kPredictionHorizon>& prediction() const noexcept { return prediction_; }
  /// [s] the frame period the prediction steps are spaced by.
  double step_period() const noexcept { return step_period_; }
  /// Once Ready: writes the world-tilt estimate (in-hand + `tool_rotation` [rad]) and the prediction
  /// into a controller's telemetry.
  void PublishTo(ControllerTelemetry& telemetry, double tool_rotation) const noexcept;

 private:
  InHandEstimatorConfig config_;
  std::unique_ptr<DpmPredictor> dpm_;
  void Publish() noexcept;                     // medians of the latest predictions

  std::array<double, kPredictionHorizon> prediction_{};
  MedianWindow now_, ahead_window_;
  double current_ = 0.0, ahead_ = 0.0;
  std::array<double, kTactilePads> pad_sum_{};     // [counts] latest frame's sum above baseline per pad
  std::array<double, kTactilePads> pad_ref_{};     // [counts] locked reference (0 = not locked)
  TactileFrame baseline_;
  bool ready_ = false;
  double step_period_ = 0.01;
  double last_angle_ = 0.0, last_time_ = -1.0;  // oracle: finite-difference rate
};

}  // namespace slip

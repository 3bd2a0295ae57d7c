#pragma once
// dpm_stopper: the paper's controller fc(v, l). Every fresh tactile frame goes into the DPM's
// window; with dropout off the model predicts the object's angle v[0..19] for the next 20 frames
// (10 ms each). The grasp is valid once `validation_frames` consecutive predictions v[l] stay below
// `validation_deg` (90 deg); after the slope the gripper closes as soon as v[l] >= target.
// l (`lookahead`, default 19) trades latency compensation (small l: overshoot) against undershoot.
// `median_frames` > 1 decides on the median of v[l] over the latest frames instead (the dynamic
// controllers' guard against single-frame outliers); the default 1 is the paper's rule.
// The decision value starts at the slope's tilt when the slope hands over and rises at most
// `max_rise_rate` per second (300 deg/s, about 2.6x the fastest free slip of the bundled objects,
// 116 deg/s over 100 ms). The contact patch, a stripe along the object, looks the same after a half
// turn, so an object tilted a degree or two against the slope reads like one just short of hanging
// (the DPM has read 150 deg there, and it never saw angles below 13 deg); the ramp needs
// (target - slope) / rate, 0.27 s for 90 deg, before such a misreading can close the gripper, and
// by then the object has turned away from upright. 0 is the paper's rule (close on v[l] alone).
// Optionally (`belief_passes` > 0) the MC-dropout 95 % band is published for the viewer.

#include <memory>

#include "controllers/common/median_window.h"
#include "controllers/common/stopper.h"
#include "engine/dpm/dpm_predictor.h"

namespace slip {

struct DpmStopperConfig {
  StopperConfig stopper;
  int lookahead = kDpmHorizon - 1;          ///< l in 0..19
  double validation = 90.0 * M_PI / 180.0;  ///< [rad] predictions below this validate the grasp
  int belief_passes = 0;                    ///< MC-dropout passes per frame for the band (0 = none)
  int median_frames = 1;                    ///< v[l] decides as the median of this many latest frames
  /// [rad/s] the decision value rises at most this fast, from the slope's tilt at the hand-over
  /// (0 = no limit, the paper's rule): by rate / tactile_rate_hz per fresh frame, so that the sensor's
  /// frames, not the robot's clock, pace it (the same on the simulator and on the bridge). It follows
  /// v[l] down at once.
  double max_rise_rate = 300.0 * M_PI / 180.0;
};

class DpmStopper final : public Stopper {
 public:
  DpmStopper(std::shared_ptr<const DpmModel> model, const DpmStopperConfig& config);
  /// `lookahead` and `target_deg` at run time.
  bool SetParameter(const std::string& key, const std::string& value) override;
  int lookahead() const { return lookahead_; }

 protected:
  void ResetEstimator(const RobotDescription& robot, const Observation& first) override;
  void Update(const Observation& obs) noexcept override;
  bool FrameValid(const Observation& obs) const noexcept override;
  bool ShouldStop(const Observation& obs) const noexcept override;

 private:
  DpmPredictor predictor_;
  int lookahead_;
  double validation_;
  int belief_passes_;
  MedianWindow decision_;       // v[l] of the latest frames
  std::uint64_t frames_ = 0;    // frames pushed (MC seed)
  bool predicted_ = false;      // a prediction of the current window exists
  double max_rise_rate_;        // [rad/s]
  double decision_value_ = 0.0; // [rad] what ShouldStop compares with the target
  double frame_period_ = 0.01;  // [s] the tactile frame period: the rise per fresh frame is rate x period
};

/// Reads `model` (a model file from `slipsim train`; required), `lookahead`, `validation_deg`,
/// `belief_passes`, `median_frames`, `max_rise_deg_s` and the stopper keys.
std::unique_ptr<Controller> MakeDpmStopper(const ControllerParams& params);

}  // namespace slip

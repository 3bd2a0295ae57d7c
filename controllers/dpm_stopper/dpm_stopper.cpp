#include "controllers/dpm_stopper/dpm_stopper.h"

#include <algorithm>
#include <string>

#include "controllers/dpm_stopper/dpm_model_cache.h"
#include "engine/core/config_error.h"

namespace slip {

DpmStopper::DpmStopper(std::shared_ptr<const DpmModel> model, const DpmStopperConfig& config)
    : Stopper("dpm_stopper", config.stopper),
      predictor_(std::move(model)),
      lookahead_(config.lookahead),
      validation_(config.validation),
      belief_passes_(config.belief_passes),
      decision_(config.median_frames),
      max_rise_rate_(config.max_rise_rate) {}

void DpmStopper::ResetEstimator(const RobotDescription& robot, const Observation& first) {
  predictor_.Reset(first.tactile_baseline);
  frames_ = 0;
  predicted_ = false;
  decision_.Reset();
  decision_value_ = config_.grasp.slope;
  if (max_rise_rate_ > 0.0 && !(robot.tactile_rate_hz > 0.0))
    throw ConfigError("dpm_stopper: the robot reports no tactile frame rate (" + std::to_string(robot.tactile_rate_hz) +
                      " Hz); the rise limit steps once per frame");
  frame_period_ = max_rise_rate_ > 0.0 ? 1.0 / robot.tactile_rate_hz : 0.0;
}

void DpmStopper::Update(const Observation& obs) noexcept {
  // one model step per fresh frame; the telemetry shows the latest prediction
  if (!obs.tactile_fresh) return;
  predictor_.Push(obs.tactile);
  ++frames_;
  if (!predictor_.Ready()) return;
  const auto& v = predictor_.Predict();
  predicted_ = true;
  telemetry_.has_prediction = true;
  telemetry_.prediction = v;
  telemetry_.estimate = v[0];
  decision_.Push(v[lookahead_]);
  const double median = decision_.Median();
  if (max_rise_rate_ <= 0.0) {
    decision_value_ = median;
  } else if (!procedure().slipping()) {
    decision_value_ = config_.grasp.slope;
  } else {
    decision_value_ = std::min(median, decision_value_ + max_rise_rate_ * frame_period_);
  }
  if (belief_passes_ > 0) {
    const DpmBelief& b = predictor_.Belief(belief_passes_, frames_);
    telemetry_.has_band = true;
    telemetry_.lower95 = b.lower95;
    telemetry_.upper95 = b.upper95;
  }
}

bool DpmStopper::FrameValid(const Observation& obs) const noexcept {
  return obs.tactile_fresh && predicted_ && telemetry_.prediction[lookahead_] < validation_;
}

bool DpmStopper::ShouldStop(const Observation&) const noexcept {
  return predicted_ && decision_value_ >= config_.target;
}

bool DpmStopper::SetParameter(const std::string& key, const std::string& value) {
  if (key != "lookahead") return Stopper::SetParameter(key, value);
  lookahead_ = ControllerParams({{key, value}}, "event").Integer(key, 0, 0, kDpmHorizon - 1);
  decision_.Reset();  // the window held another step's predictions
  return true;
}

std::unique_ptr<Controller> MakeDpmStopper(const ControllerParams& params) {
  DpmStopperConfig c;
  c.stopper = StopperConfig::FromParams(params);
  c.lookahead = params.Integer("lookahead", c.lookahead, 0, kDpmHorizon - 1);
  c.validation = params.Number("validation_deg", c.validation * 180.0 / M_PI, -360.0, 360.0) * M_PI / 180.0;
  c.belief_passes = params.Integer("belief_passes", c.belief_passes, 0, DpmPredictor::kMaxPasses);
  c.median_frames = params.Integer("median_frames", c.median_frames, 1, MedianWindow::kMax);
  c.max_rise_rate = params.Number("max_rise_deg_s", c.max_rise_rate * 180.0 / M_PI, 0.0, 1e5) * M_PI / 180.0;
  const std::string model = params.Text("model", "");
  if (model.empty())
    throw ConfigError(params.source() + ": controller 'dpm_stopper' needs parameter 'model' (a file from `slipsim train`)");
  return std::make_unique<DpmStopper>(SharedDpmModel(model), c);
}

}  // namespace slip

#include "controllers/dynamic_common/in_hand_estimator.h"

#include <cmath>

#include "controllers/dpm_stopper/dpm_model_cache.h"
#include "engine/core/config_error.h"
#include "engine/dpm/dpm_predictor.h"

namespace slip {

static_assert(kDpmHorizon == kPredictionHorizon, "the DPM publishes the controller's horizon");

InHandEstimatorConfig InHandEstimatorFromParams(const ControllerParams& params, const std::string& controller) {
  InHandEstimatorConfig c;
  const std::string source = params.Text("estimator", "dpm");
  if (source != "dpm" && source != "oracle")
    throw ConfigError(params.source() + ": " + controller + ": estimator '" + source + "': expected dpm or oracle");
  c.oracle = source == "oracle";
  c.model = params.Text("model", "");
  c.lookahead = params.Integer("lookahead", c.lookahead, 0, kPredictionHorizon - 1);
  c.convention_slope = params.Number("convention_slope_deg", 10.0, 0.0, 45.0) * M_PI / 180.0;
  if (!c.oracle && c.model.empty())
    throw ConfigError(params.source() + ": " + controller +
                      ": needs model=FILE (a DPM model file, e.g. out/reproduce/model.pt from tools/run reproduce)");
  return c;
}

InHandEstimator::InHandEstimator(const InHandEstimatorConfig& config) : config_(config) {
  if (!config_.oracle) {
    dpm_ = std::make_unique<DpmPredictor>(SharedDpmModel(config_.model));
    step_period_ = 1.0 / dpm_->frame_rate_hz();
  }
}

InHandEstimator::~InHandEstimator() = default;

void InHandEstimator::Reset(const Observation& first) {
  prediction_.fill(0.0);
  ready_ = false;
  last_time_ = -1.0;
  if (dpm_) dpm_->Reset(first.tactile_baseline);
  Update(first);
}

void InHandEstimator::Update(const Observation& obs) noexcept {
  if (config_.oracle) {
    // the truth now, extrapolated at its finite-difference rate (what a perfect predictor would say
    // for a steady slip)
    const double angle = obs.oracle.in_hand_angle;
    if (!std::isfinite(angle)) return;
    const double dt = obs.time - last_time_;
    const double rate = last_time_ >= 0.0 && dt > 0.0 ? (angle - last_angle_) / dt : 0.0;
    for (int k = 0; k < kPredictionHorizon; ++k) prediction_[k] = angle + rate * (k + 1) * step_period_;
    last_angle_ = angle;
    last_time_ = obs.time;
    ready_ = true;
    return;
  }
  if (!obs.tactile_fresh) return;
  dpm_->Push(obs.tactile);
  if (!dpm_->Ready()) return;
  const std::array<double, kDpmHorizon>& v = dpm_->Predict();
  for (int k = 0; k < kPredictionHorizon; ++k) prediction_[k] = v[k] - config_.convention_slope;
  ready_ = true;
}

}  // namespace slip

#include "controllers/dynamic_common/in_hand_estimator.h"

#include <algorithm>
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
  c.median_frames = params.Integer("median_frames", c.oracle ? 1 : c.median_frames, 1, MedianWindow::kMax);
  c.force_normalize = params.Flag("force_normalize", c.force_normalize);
  c.convention_slope = params.Number("convention_slope_deg", 10.0, 0.0, 45.0) * M_PI / 180.0;
  if (!c.oracle && c.model.empty())
    throw ConfigError(params.source() + ": " + controller +
                      ": needs model=FILE (a DPM model file, e.g. out/reproduce/model.pt from tools/run reproduce)");
  return c;
}

InHandEstimator::InHandEstimator(const InHandEstimatorConfig& config)
    : config_(config), now_(config.median_frames), ahead_window_(config.median_frames) {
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
  now_.Reset();
  ahead_window_.Reset();
  current_ = ahead_ = 0.0;
  pad_sum_.fill(0.0);
  pad_ref_.fill(0.0);
  baseline_ = first.tactile_baseline;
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
    Publish();
    return;
  }
  if (!obs.tactile_fresh) return;
  // each pad's counts above its baseline, scaled to the locked reference grip
  TactileFrame frame = obs.tactile;
  for (int p = 0; p < kTactilePads; ++p) {
    double sum = 0.0;
    for (int i = 0; i < kTaxelsPerPad; ++i) {
      const int k = p * kTaxelsPerPad + i;
      sum += static_cast<double>(frame.s[k]) - baseline_.s[k];
    }
    pad_sum_[p] = sum;
    if (!(config_.force_normalize && pad_ref_[p] > 0.0 && sum > 0.05 * pad_ref_[p])) continue;
    const double scale = pad_ref_[p] / sum;
    for (int i = 0; i < kTaxelsPerPad; ++i) {
      const int k = p * kTaxelsPerPad + i;
      const double above = (static_cast<double>(frame.s[k]) - baseline_.s[k]) * scale;
      frame.s[k] = static_cast<uint16_t>(std::clamp(std::lround(baseline_.s[k] + above), 0L, 65535L));
    }
  }
  dpm_->Push(frame);
  if (!dpm_->Ready()) return;
  const std::array<double, kDpmHorizon>& v = dpm_->Predict();
  for (int k = 0; k < kPredictionHorizon; ++k) prediction_[k] = v[k] - config_.convention_slope;
  ready_ = true;
  Publish();
}

void InHandEstimator::LockForceReference() noexcept {
  for (int p = 0; p < kTactilePads; ++p) pad_ref_[p] = std::max(0.0, pad_sum_[p]);
}

void InHandEstimator::Publish() noexcept {
  // a short median: the DPM's single-frame outliers do not reach the decisions
  now_.Push(prediction_[0]);
  ahead_window_.Push(prediction_[config_.lookahead]);
  current_ = now_.Median();
  ahead_ = ahead_window_.Median();
}

void InHandEstimator::PublishTo(ControllerTelemetry& telemetry, double tool_rotation) const noexcept {
  if (!ready_) return;
  telemetry.estimate = current_ + tool_rotation;
  telemetry.has_prediction = true;
  telemetry.prediction = prediction_;
}

}  // namespace slip

#include "engine/tactile/tactile_sensor.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "engine/tactile/taxel_forces.h"

namespace slip {
namespace {

constexpr double kTimeEpsilon = 1e-9;  // [s] slack when comparing step times with schedule times

const TactileSettings& Checked(const TactileSettings& settings) {
  CheckTactileSettings(settings);
  return settings;
}

uint16_t SaturateUint16(double counts) noexcept {
  const double r = std::floor(counts + 0.5);
  if (!(r > 0.0)) return 0;  // also NaN
  if (r > 65535.0) return 65535;
  return static_cast<uint16_t>(r);
}

bool InputValid(const PadContactInput& in) noexcept {
  if (!std::isfinite(in.normal_force) || in.normal_force < 0.0) return false;
  if (!in.slip_velocity.allFinite() || !std::isfinite(in.spin_velocity)) return false;
  for (double g : in.gap)
    if (std::isnan(g) || g == -std::numeric_limits<double>::infinity()) return false;
  return true;
}

int64_t IndexAfter(double t, double period) {
  return static_cast<int64_t>(std::floor((t + kTimeEpsilon) / period)) + 1;
}

}  // namespace

TactileSensor::TactileSensor(const TactileSettings& settings, uint64_t seed)
    : settings_(Checked(settings)),
      dt_(1.0 / settings.input_rate_hz),
      static_period_(1.0 / settings.static_refresh_hz),
      frame_period_(1.0 / settings.frame_rate_hz),
      dynamic_{{DynamicChannel(settings.dynamic, dt_), DynamicChannel(settings.dynamic, dt_)}},
      untouched_(PadContactInput::NoContact()) {
  Reset(seed);
}

void TactileSensor::Reset(uint64_t seed) {
  noise_.Seed(seed);
  for (auto& channel : dynamic_) channel.Reset();

  // per-taxel baselines, drawn even with zero spread so the noise stream does not depend on it
  for (int i = 0; i < kFrameTaxels; ++i) {
    const double b = settings_.counts.baseline + settings_.counts.baseline_spread * noise_.Normal();
    baseline_[i] = b < 0.0 ? 0.0 : (b > 65535.0 ? 65535.0 : b);
    held_counts_[i] = SaturateUint16(baseline_[i]);
  }
  forces_.fill(0.0);
  dynamic_sample_.fill(0);
  dynamic_peak_.fill(0);
  frame_ = TactileFrame{};
  frame_.s = held_counts_;

  started_ = false;
  frame_ready_ = false;
  last_t_ = 0.0;
  next_static_index_ = 0;
  next_frame_index_ = 0;
}

TactileStatus TactileSensor::Step(double t, const PadContactInput& pad0, const PadContactInput& pad1) noexcept {
  frame_ready_ = false;
  if (!std::isfinite(t) || (started_ && !(t > last_t_))) return TactileStatus::kTimeNotIncreasing;
  TactileStatus status = TactileStatus::kOk;
  if (started_ && std::abs((t - last_t_) - dt_) > 0.01 * dt_) status = TactileStatus::kRateMismatch;

  // a pad with bad values reads as untouched
  const PadContactInput* pads[kTactilePads] = {&pad0, &pad1};
  for (auto& pad : pads) {
    if (!InputValid(*pad)) {
      pad = &untouched_;
      status = TactileStatus::kBadInput;
    }
  }

  // dynamic channels: one sample per step, peak-held over the frame window
  for (int p = 0; p < kTactilePads; ++p) {
    const int16_t d = dynamic_[p].Step(*pads[p], noise_);
    dynamic_sample_[p] = d;
    if (std::abs(static_cast<int>(d)) > std::abs(static_cast<int>(dynamic_peak_[p]))) dynamic_peak_[p] = d;
  }

  // static arrays: refresh on schedule, hold in between
  if (!started_ || t >= static_cast<double>(next_static_index_) * static_period_ - kTimeEpsilon) {
    RefreshStatic(pads);
    next_static_index_ = IndexAfter(t, static_period_);
  }

  // frame: on the first step at or after each multiple of the frame period
  if (!started_) next_frame_index_ = static_cast<int64_t>(std::ceil((t - kTimeEpsilon) / frame_period_));
  if (t >= static_cast<double>(next_frame_index_) * frame_period_ - kTimeEpsilon) {
    frame_.time = t;
    frame_.s = held_counts_;
    frame_.d = dynamic_peak_;
    dynamic_peak_.fill(0);
    next_frame_index_ = IndexAfter(t, frame_period_);
    frame_ready_ = true;
  }

  started_ = true;
  last_t_ = t;
  return status;
}

void TactileSensor::RefreshStatic(const PadContactInput* const pads[kTactilePads]) noexcept {
  const StaticCountSettings& c = settings_.counts;
  std::array<double, kTaxelsPerPad> force;
  for (int p = 0; p < kTactilePads; ++p) {
    ComputeTaxelForces(settings_.layout, settings_.elastomer, *pads[p], force);
    // counts: baseline + gain * force + noise, quantised and saturated
    for (int i = 0; i < kTaxelsPerPad; ++i) {
      const int k = p * kTaxelsPerPad + i;
      forces_[k] = force[i];
      held_counts_[k] = SaturateUint16(baseline_[k] + c.gain * force[i] + c.noise_sigma * noise_.Normal());
    }
  }
}

}  // namespace slip

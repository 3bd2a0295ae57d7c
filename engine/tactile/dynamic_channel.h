#pragma once
// The dynamic ("change of pressure" / vibration) channel of one pad, sampled at every physics step.

#include <cstdint>

#include "engine/tactile/first_order_filter.h"
#include "engine/tactile/gaussian_source.h"
#include "engine/tactile/pad_contact_input.h"
#include "engine/tactile/tactile_settings.h"

namespace slip {

/// Per sample (every dt):
///   d = force_gain * highpass(normal_force)              transients of pressing (+) and releasing (-)
///     + slip_gain * v_slip * texture                     stick-slip vibration while the contact slides
///     + noise_sigma * white                              electronics floor
/// quantised to int16 counts (rounded, saturated to [-32768, 32767]). v_slip = sqrt(|slip_velocity|^2 +
/// (|spin_velocity| * patch_radius)^2) [m/s]; texture = white Gaussian band-passed by a first-order
/// high-pass at texture_low_hz and a first-order low-pass at texture_high_hz, scaled to unit RMS. The
/// slip term is off while normal_force == 0. A stuck contact at constant force reads noise only.
class DynamicChannel {
 public:
  /// dt [s] > 0: the sample period. Coefficients and the texture's RMS scale are fixed here.
  DynamicChannel(const DynamicSettings& settings, double dt);

  /// Forgets the filter state; the next sample primes the force high-pass (no start-up transient).
  void Reset() noexcept;

  /// One sample from one pad's input; draws two normals from `noise`. Allocation-free.
  int16_t Step(const PadContactInput& in, GaussianSource& noise) noexcept;

  /// [counts] the last sample before quantisation.
  double value() const { return value_; }

  /// [-] the factor that makes the band-passed white noise unit RMS.
  double texture_scale() const { return texture_scale_; }

 private:
  DynamicSettings settings_;
  HighPass1 force_highpass_;
  HighPass1 texture_highpass_;
  LowPass1 texture_lowpass_;
  double texture_scale_ = 1.0;
  double value_ = 0.0;
  bool primed_ = false;
};

/// Rounds to the nearest count (halves up) and saturates to the int16 range; NaN gives 0.
int16_t SaturateInt16(double counts) noexcept;

}  // namespace slip

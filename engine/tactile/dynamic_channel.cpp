#include "engine/tactile/dynamic_channel.h"

#include <cmath>

namespace slip {

int16_t SaturateInt16(double counts) noexcept {
  if (std::isnan(counts)) return 0;
  const double r = std::floor(counts + 0.5);
  if (r < -32768.0) return -32768;
  if (r > 32767.0) return 32767;
  return static_cast<int16_t>(r);
}

DynamicChannel::DynamicChannel(const DynamicSettings& settings, double dt) : settings_(settings) {
  force_highpass_.a = FirstOrderPole(settings.force_highpass_hz, dt);
  texture_highpass_.a = FirstOrderPole(settings.texture_low_hz, dt);
  texture_lowpass_.a = FirstOrderPole(settings.texture_high_hz, dt);

  // texture rms: white noise of unit variance through the band-pass has variance = impulse-response energy
  HighPass1 hp;
  hp.a = texture_highpass_.a;
  LowPass1 lp;
  lp.a = texture_lowpass_.a;
  double energy = 0.0;
  for (int n = 0; n < 100000; ++n) {
    const double h = lp.Step(hp.Step(n == 0 ? 1.0 : 0.0));
    energy += h * h;
    if (n > 16 && h * h < 1e-20 * energy) break;
  }
  texture_scale_ = energy > 0.0 ? 1.0 / std::sqrt(energy) : 0.0;
  Reset();
}

void DynamicChannel::Reset() noexcept {
  force_highpass_.x_prev = force_highpass_.y = 0.0;
  texture_highpass_.x_prev = texture_highpass_.y = 0.0;
  texture_lowpass_.y = 0.0;
  value_ = 0.0;
  primed_ = false;
}

int16_t DynamicChannel::Step(const PadContactInput& in, GaussianSource& noise) noexcept {
  // change of pressure: high-pass of the normal force, primed on the first sample
  const double force = in.normal_force > 0.0 ? in.normal_force : 0.0;
  if (!primed_) {
    force_highpass_.x_prev = force;
    primed_ = true;
  }
  const double pressure_change = force_highpass_.Step(force);

  // stick-slip texture: band-limited noise, always run so its state does not depend on contact
  const double texture = texture_scale_ * texture_lowpass_.Step(texture_highpass_.Step(noise.Normal()));
  const double spin_speed = std::abs(in.spin_velocity) * settings_.patch_radius;
  const double slip_speed = force > 0.0 ? std::sqrt(in.slip_velocity.squaredNorm() + spin_speed * spin_speed) : 0.0;

  value_ = settings_.force_gain * pressure_change + settings_.slip_gain * slip_speed * texture +
           settings_.noise_sigma * noise.Normal();
  return SaturateInt16(value_);
}

}  // namespace slip

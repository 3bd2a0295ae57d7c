#pragma once
// Both Robotiq tactile fingertips: static taxel arrays and dynamic channels, stepped at the physics rate,
// publishing frames at the DPM rate.

#include <array>
#include <cstdint>

#include "engine/tactile/dynamic_channel.h"
#include "engine/tactile/gaussian_source.h"
#include "engine/tactile/pad_contact_input.h"
#include "engine/core/tactile_frame.h"
#include "engine/tactile/tactile_settings.h"

namespace slip {

/// What a Step did with its input. Whatever it says, the sensor stays usable.
enum class TactileStatus {
  kOk,
  kBadInput,           ///< NaN / -inf gap, or a non-finite or negative force or velocity: pad read as untouched
  kTimeNotIncreasing,  ///< t <= the previous t: the step was ignored
  kRateMismatch,       ///< t advanced by more than 1 % off 1 / input_rate_hz (processed anyway)
};

/// Emulated tactile fingertips of both pads.
///
/// Timing (t [s] as given to Step, any origin):
///  - the dynamic channels take one sample per Step (filters designed for 1 / input_rate_hz);
///  - the static arrays refresh on the first Step after Reset and then on the first Step at or after
///    every multiple of 1 / static_refresh_hz, holding their values in between (zero-order hold);
///  - a frame is published on the first Step at or after every multiple of 1 / frame_rate_hz (including
///    the first Step when it falls on one); it carries the held static counts and, per pad, the dynamic
///    sample of largest magnitude among the Steps since the previous frame (peak hold keeps the short
///    events a plain decimation to 100 Hz would drop).
/// Static counts per taxel: round(baseline_i + gain * f_i + noise_sigma * N(0, 1)) saturated to [0, 65535],
/// f_i from ComputeTaxelForces. Randomness comes only from the seed given to Reset (or the constructor):
/// the same seed and inputs give identical frames. Step is noexcept and allocation-free.
class TactileSensor {
 public:
  /// Throws std::invalid_argument when settings are out of range (the loader checks them first).
  explicit TactileSensor(const TactileSettings& settings, uint64_t seed = 0);

  /// Restarts from the scenario seed: noise streams, per-taxel baselines, filters, timing.
  void Reset(uint64_t seed);

  /// One physics step at time t [s] with both pads' contacts.
  TactileStatus Step(double t, const PadContactInput& pad0, const PadContactInput& pad1) noexcept;

  /// True when the latest Step published a frame.
  bool FrameReady() const { return frame_ready_; }

  /// The latest published frame (all baselines, d = 0, time 0 before the first).
  const TactileFrame& frame() const { return frame_; }

  /// [N] noise-free taxel forces of the latest static refresh, index = pad * 28 + row * cols + col.
  const std::array<double, kFrameTaxels>& taxel_forces() const { return forces_; }

  /// [counts] per-taxel baselines drawn at Reset (baseline + spread * N(0, 1)), same indexing.
  const std::array<double, kFrameTaxels>& baselines() const { return baseline_; }

  /// [counts] the dynamic channel of the latest Step, per pad (the 1 kHz stream).
  const std::array<int16_t, kTactilePads>& dynamic_sample() const { return dynamic_sample_; }

  const TactileSettings& settings() const { return settings_; }

 private:
  void RefreshStatic(const PadContactInput* const pads[kTactilePads]) noexcept;

  TactileSettings settings_;
  double dt_;                                        // [s] nominal input period
  double static_period_;                             // [s]
  double frame_period_;                              // [s]
  std::array<DynamicChannel, kTactilePads> dynamic_;
  GaussianSource noise_;

  std::array<double, kFrameTaxels> baseline_{};
  std::array<double, kFrameTaxels> forces_{};
  std::array<uint16_t, kFrameTaxels> held_counts_{};
  std::array<int16_t, kTactilePads> dynamic_sample_{};
  std::array<int16_t, kTactilePads> dynamic_peak_{};
  TactileFrame frame_;

  PadContactInput untouched_;   // stands in for a pad with bad input

  bool started_ = false;
  bool frame_ready_ = false;
  double last_t_ = 0.0;            // [s]
  int64_t next_static_index_ = 0;  // next refresh at index * static_period_
  int64_t next_frame_index_ = 0;   // next frame at index * frame_period_
};

}  // namespace slip

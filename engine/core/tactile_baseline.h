#pragma once
// The fingertips' open-gripper baseline: the mean of N frames taken while nothing touches the pads,
// what a controller subtracts to see contact. A RobotInterface feeds it at Connect (simulated or real
// sensor alike) and hands the result out in every Observation.

#include <array>
#include <cstdint>

#include "engine/core/tactile_frame.h"

namespace slip {

class TactileBaseline {
 public:
  enum class State : std::uint8_t {
    kCollecting,  ///< fewer than the wanted frames so far
    kReady,       ///< baseline() holds the mean; further frames are ignored
  };

  /// `frames`: how many frames the mean takes (at least 1; throws std::invalid_argument otherwise).
  explicit TactileBaseline(int frames);

  /// Starts over (collecting).
  void Reset() noexcept;
  /// Adds one frame (a fresh one: the caller feeds each sensor frame once); returns the new state.
  State Add(const TactileFrame& frame) noexcept;

  State state() const noexcept { return state_; }
  bool ready() const noexcept { return state_ == State::kReady; }
  int frames_wanted() const noexcept { return wanted_; }
  int frames_added() const noexcept { return added_; }
  /// Once ready: per taxel the mean count rounded to the nearest (halves away from zero), the dynamic
  /// channel zero, the time of the last frame added [s]. While collecting: an all-zero frame.
  const TactileFrame& baseline() const noexcept { return baseline_; }

 private:
  int wanted_ = 1;
  int added_ = 0;
  State state_ = State::kCollecting;
  std::array<double, kFrameTaxels> sum_{};  // [counts]
  TactileFrame baseline_;
};

}  // namespace slip

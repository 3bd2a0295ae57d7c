#include "engine/core/tactile_baseline.h"

#include <cmath>
#include <stdexcept>

namespace slip {

TactileBaseline::TactileBaseline(int frames) : wanted_(frames) {
  if (frames < 1) throw std::invalid_argument("TactileBaseline: at least one frame");
}

void TactileBaseline::Reset() noexcept {
  added_ = 0;
  state_ = State::kCollecting;
  sum_.fill(0.0);
  baseline_ = TactileFrame{};
}

TactileBaseline::State TactileBaseline::Add(const TactileFrame& frame) noexcept {
  if (state_ == State::kReady) return state_;
  for (int k = 0; k < kFrameTaxels; ++k) sum_[k] += frame.s[k];
  if (++added_ < wanted_) return state_;
  baseline_.time = frame.time;
  for (int k = 0; k < kFrameTaxels; ++k) baseline_.s[k] = static_cast<uint16_t>(std::lround(sum_[k] / added_));
  baseline_.d = {0, 0};
  state_ = State::kReady;
  return state_;
}

}  // namespace slip

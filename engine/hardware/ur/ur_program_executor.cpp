#include "engine/hardware/ur/ur_program_executor.h"

namespace slip::hw {

UrProgramExecutor::UrProgramExecutor(const UrControlProgramParams& params, const UrInputRegisters& at_start) noexcept
    : params_(params), last_counter_(at_start.ints[static_cast<std::size_t>(params.register_base + kUrCounterRegister)]) {}

UrProgramCycle UrProgramExecutor::Step(const UrInputRegisters& r) noexcept {
  const auto base = static_cast<std::size_t>(params_.register_base);
  UrProgramCycle out;
  const std::int32_t counter = r.ints[base + kUrCounterRegister];
  if (counter == last_counter_) {
    ++stale_;
  } else {
    stale_ = 0;
    last_counter_ = counter;
  }
  if (tripped_) {
    out.state = UrProgramState::kWatchdogStop;
    out.motion = UrMotion::kStop;
    return out;
  }
  if (stale_ >= params_.watchdog_cycles) {
    tripped_ = true;
    has_target_ = false;
    out.state = UrProgramState::kWatchdogStop;
    out.motion = UrMotion::kStop;
    out.executed_motion = true;
    out.watchdog_tripped = true;
    return out;
  }
  const auto command = static_cast<UrCommandWord>(r.ints[base + kUrCommandRegister]);
  if (command == UrCommandWord::kServoJ) {
    for (std::size_t i = 0; i < 6; ++i) target_[i] = r.doubles[base + kUrTargetRegister + i];
    has_target_ = true;
    stopped_ = false;
    out.motion = UrMotion::kServoJ;
    out.executed_motion = true;
  } else if (command == UrCommandWord::kStop) {
    has_target_ = false;
    out.motion = UrMotion::kStop;
    out.executed_motion = !stopped_;
    stopped_ = true;
  } else if (has_target_) {
    out.motion = UrMotion::kServoJ;
    out.executed_motion = true;
  }
  out.has_target = has_target_;
  out.q = target_;
  return out;
}

}  // namespace slip::hw

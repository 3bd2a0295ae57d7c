#pragma once
// The simulator's executor of the bridge's control program: one call per control cycle does what one
// pass of the program's loop does (ur_control_program.h), on the current input registers.

#include <array>
#include <cstdint>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/ur/ur_control_program.h"

namespace slip::hw {

/// The RTDE input registers a program reads (all 48 of each kind).
struct UrInputRegisters {
  std::array<std::int32_t, 48> ints{};
  std::array<double, 48> doubles{};
};

struct UrProgramCycle {
  UrProgramState state = UrProgramState::kRunning;
  UrMotion motion = UrMotion::kHold;
  bool has_target = false;        ///< kHold with a target keeps servoing to it
  std::array<double, 6> q{};      ///< [rad]
  bool executed_motion = false;   ///< this pass called servoj or stopj
  bool watchdog_tripped = false;  ///< this pass tripped the watchdog
};

class UrProgramExecutor {
 public:
  /// Starts the program on the registers as they are (it reads the counter once before its loop).
  UrProgramExecutor(const UrControlProgramParams& params, const UrInputRegisters& at_start) noexcept;

  UrProgramCycle Step(const UrInputRegisters& registers) noexcept;
  const UrControlProgramParams& params() const noexcept { return params_; }
  UrProgramState state() const noexcept { return tripped_ ? UrProgramState::kWatchdogStop : UrProgramState::kRunning; }

 private:
  UrControlProgramParams params_;
  std::int32_t last_counter_ = 0;
  int stale_ = 0;
  bool tripped_ = false;
  bool stopped_ = false;
  bool has_target_ = false;
  std::array<double, 6> target_{};
};

}  // namespace slip::hw

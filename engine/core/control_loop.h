#pragma once
// One control tick, in order: read (robot state + tactile frame) -> controller step -> safety filter ->
// write (through the robot's latency). The same loop drives SimRobot and the hardware bridge.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/controller.h"
#include "engine/core/robot_interface.h"
#include "engine/core/safety_filter.h"

namespace slip {

struct LatencySummary {
  std::int64_t samples = 0;
  double p50 = 0.0, p99 = 0.0, max = 0.0;  ///< controller Step wall time [s]
};

class ControlLoop {
 public:
  /// `latency_capacity`: Step timings kept (preallocated; later ticks overwrite the oldest).
  explicit ControlLoop(RobotInterface& robot, std::size_t latency_capacity = 1 << 16);

  /// Reads the first observation and resets `controller` with it. Throws ConfigError when the
  /// controller's rate is not the robot's tick rate, or when its Reset does.
  IoStatus Start(Controller& controller);
  /// One tick with the current controller.
  IoStatus Tick() noexcept;
  /// Replaces the controller between ticks; it is reset with the latest observation.
  void SwapController(Controller& controller);

  const Observation& observation() const { return obs_; }
  const Command& last_command() const { return command_; }
  const Controller* controller() const { return controller_; }
  const SafetyFilterStats& safety() const { return filter_.stats(); }
  std::int64_t ticks() const { return ticks_; }
  LatencySummary StepLatency() const;

 private:
  void CheckRate(const Controller& controller) const;

  RobotInterface& robot_;
  RobotDescription description_;
  SafetyFilter filter_;
  Controller* controller_ = nullptr;
  Observation obs_;
  Command command_;
  std::int64_t ticks_ = 0;
  std::vector<double> step_seconds_;  // ring buffer of Step wall times [s]
};

}  // namespace slip

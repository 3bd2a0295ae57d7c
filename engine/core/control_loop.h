#pragma once
// One control tick, in order: read (robot state + tactile frame) -> controller step -> safety filter ->
// write (through the robot's latency). The same loop drives SimRobot and the hardware bridge.
//
// What the loop guards, every tick (engine/README.md, "The control loop's safety"):
// - the safety filter: finite targets inside the joint limits, at most one tick's travel at the
//   joint speed limit (the tool rotation likewise);
// - a stale robot: `stale_ticks` reads in a row whose Observation::time does not advance, or without
//   a fresh tactile frame, end the episode as failed; the last write is SafeCommand();
// - faults: a protective stop or a gripper fault (gFLT != 0) in an observation ends the episode as
//   failed in the tick that read it (the controller never sees it); the last write is SafeCommand();
// - deadlines: Step, or Tick's work before its Read (step, filter, write), taking longer than the tick
//   period, and on a real-time robot a Read returning more than a period after the previous one (the
//   caller's work between ticks shows here), are counted.
// Tick and Start return kFailed with failure_reason() (one line); the status is sticky.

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

/// Missed deadlines of a run (each counted once per tick).
struct DeadlineStats {
  std::int64_t step_overruns = 0;  ///< ticks whose Controller::Step took longer than the tick period
  std::int64_t tick_overruns = 0;  ///< ticks whose work in Tick before the next Read (step, filter,
                                   ///< write) took longer than the tick period
  std::int64_t late_reads = 0;     ///< real-time robots only: Reads returning more than a period
                                   ///< (plus `read_tolerance`) after the previous Read returned
  std::int64_t total() const { return step_overruns + tick_overruns + late_reads; }
};

/// Wall clock for the deadline and latency statistics [s]; tests pass a fake one.
using LoopClock = double (*)() noexcept;
/// std::chrono::steady_clock in seconds.
double SteadyClockSeconds() noexcept;

struct ControlLoopConfig {
  /// k: reads in a row without a fresh robot state (time not advancing), or without a fresh tactile
  /// frame, before the loop fails the episode. 3 ticks = 30 ms at 100 Hz: two lost frames in a row
  /// pass (a USB hiccup), while an object in its fast fall (up to ~350 deg/s) turns about 10 deg
  /// before the loop reacts. Scaled up for a tactile rate below the tick rate (k frame periods).
  int stale_ticks = 3;
  /// [fraction of the tick period] jitter a real-time robot's Read may have before it counts late
  double read_tolerance = 0.1;
  std::size_t latency_capacity = 1 << 16;  ///< Step timings kept (preallocated; then the oldest go)
  LoopClock clock = SteadyClockSeconds;
};

class ControlLoop {
 public:
  /// Throws ConfigError for a non-positive stale_ticks or a description without a tick rate.
  explicit ControlLoop(RobotInterface& robot, const ControlLoopConfig& config = {});

  /// What the loop sends when it stops the episode on a stale robot or a fault: Hold (the arm keeps
  /// its latest target) and no gripper write, so the gripper keeps its last request. For an object
  /// slipping in a loose grasp that is the bounded outcome: it pivots at most down to hanging under
  /// the pads and stays in the hand; opening would drop it, and closing on stale or faulty data
  /// would squeeze it at a force no controller chose.
  static Command SafeCommand() { return Command::Hold(); }

  /// Reads the first observation and resets `controller` with it. Throws ConfigError when the
  /// controller's rate is not the robot's tick rate, or when its Reset does.
  [[nodiscard]] IoStatus Start(Controller& controller);
  /// One tick with the current controller.
  [[nodiscard]] IoStatus Tick() noexcept;
  /// Replaces the controller between ticks; it is reset with the latest observation.
  void SwapController(Controller& controller);

  const Observation& observation() const { return obs_; }
  const Command& last_command() const { return command_; }
  const Controller* controller() const { return controller_; }
  const SafetyFilterStats& safety() const { return filter_.stats(); }
  const DeadlineStats& deadlines() const { return deadlines_; }
  std::int64_t ticks() const { return ticks_; }
  /// kOk while running, else how the episode ended.
  IoStatus status() const { return status_; }
  /// One line saying why the episode failed ("" unless status() is kFailed).
  const char* failure_reason() const { return reason_; }
  /// Reads in a row without an advancing robot time / without a fresh tactile frame, and the limit
  /// for the latter (stale_ticks scaled by the tick-to-frame rate ratio).
  int stale_state_reads() const { return stale_state_; }
  int stale_tactile_reads() const { return stale_tactile_; }
  int tactile_stale_limit() const { return tactile_limit_; }
  LatencySummary StepLatency() const;

 private:
  void CheckRate(const Controller& controller) const;
  /// Checks the observation just read (faults, staleness); returns the tick's status.
  IoStatus AfterRead(IoStatus read) noexcept;
  /// Ends the episode as failed: sends SafeCommand (unless the robot itself failed) and keeps the reason.
  IoStatus Fail(bool send_safe_command, const char* format, ...) noexcept __attribute__((format(printf, 3, 4)));

  RobotInterface& robot_;
  ControlLoopConfig config_;
  RobotDescription description_;
  SafetyFilter filter_;
  double period_ = 0.0;                // [s] of one tick
  int tactile_limit_ = 0;
  Controller* controller_ = nullptr;
  Observation obs_;
  Command command_;
  std::int64_t ticks_ = 0;
  std::vector<double> step_seconds_;   // ring buffer of Step wall times [s]
  DeadlineStats deadlines_;
  IoStatus status_ = IoStatus::kOk;
  char reason_[256] = "";
  bool started_ = false;
  double last_read_wall_ = 0.0;        // [s] loop clock when the latest Read returned
  double last_state_time_ = 0.0;       // [s] robot time of the latest advancing observation
  int stale_state_ = 0;
  int stale_tactile_ = 0;
};

}  // namespace slip

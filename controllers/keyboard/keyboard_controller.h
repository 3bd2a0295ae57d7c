#pragma once
// keyboard: a person's controller for the viewer. The viewer (any thread) queues events between
// ticks through a small thread-safe API; Step applies the queued events in order (gripper one unit
// open/closed, wrist by a step, the initial slope, close fully) and otherwise holds. No grasp
// procedure: the person does it (e.g. CloseFully, then Open a few units, then Slope).

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>

#include "engine/core/controller.h"
#include "engine/core/controller_params.h"

namespace slip {

enum class KeyboardEvent : std::uint8_t {
  kOpenUnit,    ///< open the gripper by one position unit (from gPR, or gPO after a stop on the object)
  kCloseUnit,   ///< close it by one unit
  kTurnPlus,    ///< turn the wrist about the grasp axis by +step (the slip direction)
  kTurnMinus,   ///< by -step
  kSlope,       ///< give the initial slope (turn the wrist to `slope_deg` from the start)
  kCloseFully,  ///< close fully with full force (255/255/255)
};

struct KeyboardConfig {
  double rate_hz = 100.0;
  double turn_step = 5.0 * M_PI / 180.0;  ///< [rad] per kTurn event
  double slope = 10.0 * M_PI / 180.0;     ///< [rad]
  std::uint8_t speed = 0;                 ///< rSP of the unit moves
  std::uint8_t force = 255;               ///< rFR of every gripper write
};

class KeyboardController final : public Controller {
 public:
  explicit KeyboardController(const KeyboardConfig& config);
  ControllerInfo Info() const override;
  void Reset(const RobotDescription& robot, const Observation& first) override;
  Command Step(const Observation& obs) noexcept override;

  /// Queues one event (thread-safe, any thread). False when the queue is full (the event is dropped).
  bool Push(KeyboardEvent event);
  /// Events queued and not yet applied.
  int pending() const;

  static constexpr int kQueueCapacity = 64;

 private:
  KeyboardConfig config_;
  // multi-producer (mutex), single-consumer (Step, lock-free) ring buffer
  std::array<KeyboardEvent, kQueueCapacity> queue_{};
  std::atomic<std::uint32_t> head_{0};   // next slot Step reads
  std::atomic<std::uint32_t> tail_{0};   // next slot Push writes
  std::mutex push_mutex_;
  int position_ = 0;                     // [register] latest position request
  double rotation_ = 0.0;                // [rad] latest tool rotation target
};

/// Reads `rate_hz`, `turn_step_deg`, `slope_deg`, `speed`, `force`.
std::unique_ptr<Controller> MakeKeyboardController(const ControllerParams& params);

}  // namespace slip

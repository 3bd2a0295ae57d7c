#pragma once
// One loop for sim and real (ros2_control's read -> update -> write): only the RobotInterface behind
// it changes, SimRobot (Bullet) or the hardware bridge.
//
// The contract every implementation keeps (tests/support/robot_contract.h checks it):
// - Describe works before and after Connect (Connect may refine the limits, never the rates);
// - Read and Write before Connect return kFailed with a reason;
// - the first Read after Connect returns the state at Connect; each later Read returns one tick later
//   (Observation::time advances by 1 / tick_rate_hz);
// - kFinished and kFailed are sticky: once Read or Write returned one, every later Read and Write
//   returns it too and changes nothing on the robot;
// - Read, Write and failure_reason neither allocate nor throw.

#include <cstdint>

#include "engine/core/command.h"
#include "engine/core/controller.h"
#include "engine/core/observation.h"

namespace slip {

enum class [[nodiscard]] IoStatus : std::uint8_t {
  kOk,
  kFinished,      ///< the episode is over (simulated time used up, the script played)
  kFailed,        ///< the physics blew up or the link to the robot broke: stop the episode
};

/// "ok", "finished" or "failed".
const char* IoStatusName(IoStatus status) noexcept;

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  virtual RobotDescription Describe() const = 0;
  virtual void Connect() = 0;                              ///< may throw ConfigError
  virtual void Disconnect() noexcept = 0;
  /// Waits for the next control tick (the simulator advances physics to it) and fills `obs`.
  [[nodiscard]] virtual IoStatus Read(Observation& obs) noexcept = 0;
  /// Sends a command; it takes effect through the robot's latency (UR cycle, gripper latency).
  [[nodiscard]] virtual IoStatus Write(const Command& cmd) noexcept = 0;
  /// One line saying why the latest Read or Write returned kFailed ("" while none did). The text
  /// stays valid until the next call on the robot.
  virtual const char* failure_reason() const noexcept = 0;
  /// True when Read blocks until the robot's next tick in wall-clock time (hardware); false for a
  /// simulator that computes the next tick as fast as it can. The loop counts late reads only then.
  virtual bool real_time() const noexcept = 0;
};

}  // namespace slip

#pragma once
// One loop for sim and real (ros2_control's read -> update -> write): only the RobotInterface behind
// it changes, SimRobot (Bullet) or the hardware bridge.

#include <cstdint>

#include "engine/core/command.h"
#include "engine/core/controller.h"
#include "engine/core/observation.h"

namespace slip {

enum class IoStatus : std::uint8_t {
  kOk,
  kFinished,      ///< the episode is over (simulated time used up)
  kFailed,        ///< the physics blew up or the link to the robot broke: stop the episode
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  virtual RobotDescription Describe() const = 0;
  virtual void Connect() = 0;                              ///< may throw ConfigError
  virtual void Disconnect() noexcept = 0;
  /// Waits for the next control tick (the simulator advances physics to it) and fills `obs`.
  virtual IoStatus Read(Observation& obs) noexcept = 0;
  /// Sends a command; it takes effect through the robot's latency (UR cycle, gripper latency).
  virtual IoStatus Write(const Command& cmd) noexcept = 0;
};

}  // namespace slip

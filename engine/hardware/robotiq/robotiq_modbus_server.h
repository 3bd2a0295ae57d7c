#pragma once
// The simulated 2F-85 behind its Modbus RTU protocol on a pseudo-terminal: a client (the bridge's
// RobotiqModbusLink, pymodbus, Robotiq's own tools) opens device_path() as if it were the USB
// RS-485 adapter. Answers slave `slave_id` only: FC03 and FC04 read the status block at 0x07D0,
// FC16 writes the request block at 0x03E8, FC23 does both; other addresses or functions get a
// Modbus exception reply. A thread of its own serves requests; the bank carries the registers.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/serial/pseudo_terminal.h"

namespace slip::hw {

struct RobotiqModbusServerConfig {
  int slave_id = 9;  ///< the 2F-85's factory slave address
};

/// What the server has seen (for tests and the serve log).
struct ModbusServerCounters {
  std::uint64_t requests = 0;    ///< well-formed requests to our slave id answered
  std::uint64_t exceptions = 0;  ///< of those, answered with an exception (bad address, function)
  std::uint64_t bad_frames = 0;  ///< bytes dropped to resynchronise (bad CRC, garbage)
  std::uint64_t other_slave = 0; ///< well-formed requests for another slave id (not answered)
};

class RobotiqModbusServer {
 public:
  /// Opens the pseudo-terminal and starts serving `bank`, which must outlive the server.
  /// Throws HardwareError when no pseudo-terminal can be opened.
  explicit RobotiqModbusServer(GripperRegisterBank& bank, RobotiqModbusServerConfig config = {});
  ~RobotiqModbusServer();
  RobotiqModbusServer(const RobotiqModbusServer&) = delete;
  RobotiqModbusServer& operator=(const RobotiqModbusServer&) = delete;

  /// The path clients open (print it), e.g. /dev/pts/7.
  const std::string& device_path() const noexcept { return pty_.slave_path(); }
  ModbusServerCounters counters() const noexcept;
  /// Stops serving and closes the pseudo-terminal: clients see the device go away.
  void Stop() noexcept;

 private:
  void Serve() noexcept;

  GripperRegisterBank& bank_;
  RobotiqModbusServerConfig config_;
  PseudoTerminal pty_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> requests_{0}, exceptions_{0}, bad_frames_{0}, other_slave_{0};
  std::thread thread_;
};

}  // namespace slip::hw

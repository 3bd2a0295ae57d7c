#pragma once
// The controller's side of RTDE (TCP 30004) for the simulator: accepts any number of clients, each with
// its protocol version (2, or 1), one output recipe at a frequency divider of the control rate and
// input recipes with ids 1, 2, ... per connection. Input fields belong to the first connection that set
// them up; another connection asking for them gets IN_USE. Unknown fields are NOT_FOUND. No package is
// sent that a client did not ask for before it starts (ur_rtde reads exactly one package per request).
// One thread serves the sockets; Publish / WaitForInputs / inputs() are called from the simulation loop.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/ur/rtde_protocol.h"
#include "engine/hardware/ur/ur_program_executor.h"

namespace slip::hw {

struct RtdeServerConfig {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 30004;            ///< 0 = the OS picks
  double frequency_hz = 125.0;           ///< [Hz] control rate = the highest output frequency
  RtdeControllerVersion version{3, 15, 8, 106339};
  std::function<void(const std::string& line)> log;  ///< from the server thread; empty = stderr
};

/// What one control cycle publishes: the values output fields read. Fields it does not model read 0.
struct RtdeOutputSnapshot {
  UrArmState arm;                        ///< every field as the controller reports it
  std::uint32_t robot_status_bits = 0;   ///< bit 0 power on, 1 program running
  std::uint32_t safety_status_bits = 0;  ///< bit 0 normal, 2 protective stopped, ...
  std::array<std::int32_t, 48> output_ints{};
  std::array<double, 48> output_doubles{};
};

class RtdeServer {
 public:
  explicit RtdeServer(RtdeServerConfig config);
  ~RtdeServer();
  RtdeServer(const RtdeServer&) = delete;
  RtdeServer& operator=(const RtdeServer&) = delete;

  /// Binds and starts the thread. Throws HardwareError.
  void Start();
  void Stop() noexcept;
  std::uint16_t port() const noexcept;

  /// Sends a data package to every started client whose divider falls on this cycle.
  void Publish(const RtdeOutputSnapshot& snapshot);
  /// True once every started client that has sent inputs before has sent one since the last Publish
  /// (at once when there is none); false after `timeout_s` [s].
  bool WaitForInputs(double timeout_s);
  /// The input registers as the clients last wrote them.
  UrInputRegisters inputs() const;

  std::uint64_t connections_accepted() const noexcept;
  std::uint64_t inputs_received() const noexcept;
  /// Clients connected now.
  int connections() const;

  /// Fault injection: closes every client connection.
  void DropClients();
  /// Fault injection: writes `bytes` as they are to every started client (e.g. a malformed package).
  void SendRaw(const std::vector<std::uint8_t>& bytes);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slip::hw

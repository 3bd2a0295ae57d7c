#pragma once
// The simulated 2F-85 behind the Robotiq URCap's socket protocol (TCP 63352 on the controller):
// text lines `SET VAR n [VAR n ...]` answered `ack`, `GET VAR` answered `VAR n`, over the shared
// register bank. Several clients at once (URScript's socket functions and a bridge). Binds
// 127.0.0.1 unless told otherwise; port 0 lets the OS pick (tests).

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "engine/hardware/net/tcp_listener.h"
#include "engine/hardware/net/tcp_stream.h"
#include "engine/hardware/robotiq/gripper_register_bank.h"

namespace slip::hw {

struct RobotiqUrcapServerConfig {
  std::string bind_address = "127.0.0.1";  ///< IPv4 address to listen on
  int port = 63352;                        ///< TCP port; 0 = any free port (read it back with port())
};

struct UrcapServerCounters {
  std::uint64_t connections = 0;  ///< clients accepted so far
  std::uint64_t sets = 0;         ///< SET lines applied
  std::uint64_t gets = 0;         ///< GET lines answered
  std::uint64_t bad_lines = 0;    ///< lines out of protocol (answered as the URCap does, or dropped)
};

class RobotiqUrcapServer {
 public:
  /// Listens and starts serving `bank`, which must outlive the server. Throws HardwareError
  /// "urcap server ADDRESS:PORT: problem" when it cannot listen.
  explicit RobotiqUrcapServer(GripperRegisterBank& bank, RobotiqUrcapServerConfig config = {});
  ~RobotiqUrcapServer();
  RobotiqUrcapServer(const RobotiqUrcapServer&) = delete;
  RobotiqUrcapServer& operator=(const RobotiqUrcapServer&) = delete;

  /// The port it listens on (the OS's pick when the config said 0).
  int port() const noexcept { return port_; }
  UrcapServerCounters counters() const noexcept;
  /// Closes the listener and every client connection.
  void Stop() noexcept;

 private:
  struct Client {
    TcpStream stream;
    std::atomic<bool> done{false};
    std::thread thread;
  };

  void AcceptLoop() noexcept;
  void ServeClient(Client& client) noexcept;

  GripperRegisterBank& bank_;
  TcpListener listener_;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> connections_{0}, sets_{0}, gets_{0}, bad_lines_{0};
  std::vector<std::unique_ptr<Client>> clients_;  // the accept thread's (Stop's once it ended)
  std::thread accept_thread_;
};

}  // namespace slip::hw

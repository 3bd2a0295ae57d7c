#pragma once
// A small line-oriented TCP server, one thread for several listening ports: the dashboard (29999) and
// the script ports (30001/30002) of the simulated controller. Each received line ('\n', a trailing '\r'
// dropped) goes to a handler, whose reply (if any) is sent back with '\n'.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slip::hw {

struct UrLineServerHandlers {
  /// A client connected to listener `port_index`; returns a greeting line (or nullopt).
  std::function<std::optional<std::string>(int port_index, int client)> on_connect;
  /// One line; returns the reply line (or nullopt). `close` set true closes the client after the reply.
  std::function<std::optional<std::string>(int port_index, int client, const std::string& line, bool& close)> on_line;
  /// The client left; `rest` is an unterminated last line ("" when none).
  std::function<void(int port_index, int client, const std::string& rest)> on_close;
};

class UrLineServer {
 public:
  UrLineServer();
  ~UrLineServer();
  UrLineServer(const UrLineServer&) = delete;
  UrLineServer& operator=(const UrLineServer&) = delete;

  /// Binds `address` on each port (0 = the OS picks) and starts the thread. Throws HardwareError.
  void Start(const std::string& address, const std::vector<std::uint16_t>& ports, UrLineServerHandlers handlers);
  void Stop() noexcept;
  /// The bound port of listener `index`.
  std::uint16_t port(int index) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slip::hw

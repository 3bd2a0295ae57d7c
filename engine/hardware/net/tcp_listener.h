#pragma once
// A listening TCP socket for the simulator's servers: bind address:port (port 0 = the OS picks),
// read the bound port back, accept with a timeout (so a server thread can notice it should stop).

#include <cstdint>
#include <string>

#include "engine/hardware/net/tcp_stream.h"

namespace slip::hw {

class TcpListener {
 public:
  TcpListener() noexcept = default;
  ~TcpListener();
  TcpListener(TcpListener&& other) noexcept;
  TcpListener& operator=(TcpListener&& other) noexcept;
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  /// Binds a numeric IPv4 address ("127.0.0.1", "0.0.0.0") and port (0 = any free one) and listens.
  /// Throws HardwareError ("tcp listen 127.0.0.1:30004: bind: Address already in use").
  static TcpListener Bind(const std::string& address, std::uint16_t port);

  /// Waits up to `timeout_s` [s] for a client. True with `out` connected (TCP_NODELAY); false on a
  /// timeout (error() empty) or an error (error() says it).
  bool Accept(TcpStream& out, double timeout_s) noexcept;
  void Close() noexcept;

  bool is_open() const noexcept { return fd_ >= 0; }
  /// The listening socket (for a server's own poll over several sockets).
  int fd() const noexcept { return fd_; }
  /// The bound port (the one the OS picked for port 0).
  std::uint16_t port() const noexcept { return port_; }
  const char* error() const noexcept { return error_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  char error_[160] = {};
};

}  // namespace slip::hw

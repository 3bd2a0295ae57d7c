#pragma once
// A TCP connection for the hardware links and their servers: connect with a timeout, read what is
// there with a timeout, write all, close. After Connect/accept nothing throws or allocates: calls
// return a status and error() holds one line (with the errno text) until the next call.

#include <cstddef>
#include <cstdint>
#include <string>

namespace slip::hw {

class TcpStream {
 public:
  TcpStream() noexcept = default;
  /// Takes ownership of a connected socket (what TcpListener::Accept hands over).
  TcpStream(int fd, const char* peer) noexcept;
  ~TcpStream();
  TcpStream(TcpStream&& other) noexcept;
  TcpStream& operator=(TcpStream&& other) noexcept;
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;

  /// Connects to host:port (name or numeric address) within `timeout_s` [s], with TCP_NODELAY.
  /// Throws HardwareError ("tcp host:port: connect: Connection refused").
  static TcpStream Connect(const std::string& host, std::uint16_t port, double timeout_s);

  /// Reads what is there, waiting up to `timeout_s` [s] for the first byte (0 = do not wait).
  /// Returns the byte count (> 0), 0 on timeout, -1 when the peer closed or on an error (error()).
  std::ptrdiff_t ReadSome(void* buffer, std::size_t capacity, double timeout_s) noexcept;
  /// Writes all `size` bytes within `timeout_s` [s]; false on a timeout or an error (error()).
  bool WriteAll(const void* data, std::size_t size, double timeout_s) noexcept;
  void Close() noexcept;

  bool is_open() const noexcept { return fd_ >= 0; }
  int fd() const noexcept { return fd_; }
  /// "address:port" of the other side.
  const char* peer() const noexcept { return peer_; }
  /// The last failure in one line, or "" when none.
  const char* error() const noexcept { return error_; }

 private:
  void SetError(const char* what, int errnum) noexcept;

  int fd_ = -1;
  char peer_[64] = {};
  char error_[160] = {};
};

}  // namespace slip::hw

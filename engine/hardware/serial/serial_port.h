#pragma once
// A serial device (USB CDC or RS-485 adapter, or a pseudo-terminal's slave side) opened raw,
// 115200 8N1, no flow control, locked against a second opener (flock).

#include <cstddef>
#include <cstdint>
#include <string>

namespace slip::hw {

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Opens `path` raw at `baud` [bit/s] (9600, 19200, 38400, 57600, 115200 or 230400) and drops
  /// whatever was queued. Throws HardwareError "serial PATH: problem" (missing device, no
  /// permission, not a terminal, held by another process).
  void Open(const std::string& path, int baud = 115200);
  void Close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }
  const std::string& path() const noexcept { return path_; }
  int fd() const noexcept { return fd_; }

  /// Up to `size` bytes within `timeout_s` [s]: the count, 0 on timeout, -1 when the device failed
  /// or went away (errno set, EIO when unplugged or the pseudo-terminal's master closed).
  long Read(std::uint8_t* data, std::size_t size, double timeout_s) noexcept;
  /// All of `size` bytes within `timeout_s` [s]; false with errno set.
  bool Write(const std::uint8_t* data, std::size_t size, double timeout_s) noexcept;

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace slip::hw

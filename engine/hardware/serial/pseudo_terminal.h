#pragma once
// A pseudo-terminal pair for a simulated serial device: the server keeps the master side, a
// client opens the slave path (print it) as if it were /dev/ttyUSB0.
// The pair also holds the slave side open itself, so the master never sees a hang-up while no
// client is attached (a client may come and go), and sets the line raw (no echo, no line editing).

#include <cstddef>
#include <cstdint>
#include <string>

namespace slip::hw {

class PseudoTerminal {
 public:
  /// Opens a pair (posix_openpt). Throws HardwareError "pseudo-terminal: problem".
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  /// The path a client opens, e.g. /dev/pts/7.
  const std::string& slave_path() const noexcept { return slave_path_; }
  int master_fd() const noexcept { return master_; }
  bool is_open() const noexcept { return master_ >= 0; }

  /// Bytes a client wrote: the count, 0 on timeout, -1 on an error (errno set).
  long Read(std::uint8_t* data, std::size_t size, double timeout_s) noexcept;
  /// Bytes to the client, all within `timeout_s` [s]; false when there was no room (no client
  /// reading: errno = ETIMEDOUT) or on an error.
  bool Write(const std::uint8_t* data, std::size_t size, double timeout_s) noexcept;
  /// Bytes written to the client that it has not read yet (-1 on an error).
  long PendingToClient() const noexcept;
  /// Closes both sides: a client then reads EIO (the device went away).
  void Close() noexcept;

 private:
  int master_ = -1;
  int slave_hold_ = -1;
  std::string slave_path_;
};

}  // namespace slip::hw

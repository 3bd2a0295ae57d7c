#pragma once
// Blocking-with-timeout I/O on a non-blocking file descriptor (serial ports, pseudo-terminals).
// All calls are noexcept and allocation-free; errno says why a call failed.

#include <cstddef>
#include <cstdint>

namespace slip::hw {

/// Waits until `fd` has bytes to read, at most `timeout_s` [s]: 1 readable, 0 timeout,
/// -1 error or hang-up (the other end closed: errno = EIO).
int WaitReadable(int fd, double timeout_s) noexcept;

/// Reads up to `size` bytes, waiting at most `timeout_s` [s] for the first: the count read,
/// 0 on timeout, -1 on an error or hang-up (errno set; EIO when the other end closed).
long ReadWithTimeout(int fd, std::uint8_t* data, std::size_t size, double timeout_s) noexcept;

/// Writes all `size` bytes, waiting at most `timeout_s` [s] in total for room: false on an error
/// (errno set) or when the time ran out (errno = ETIMEDOUT).
bool WriteAll(int fd, const std::uint8_t* data, std::size_t size, double timeout_s) noexcept;

/// Raw mode, 8N1, no flow control, the given baud rate (a termios Bxxx constant), VMIN = VTIME = 0.
/// Returns false with errno set.
bool ConfigureRawTermios(int fd, unsigned baud_constant) noexcept;

/// Asks a USB serial driver for low latency (ASYNC_LOW_LATENCY: an FTDI adapter's latency timer
/// goes from 16 ms to 1 ms). Best effort: false where the device has no such setting (a
/// pseudo-terminal, a CDC ACM device), which changes nothing.
bool RequestLowLatency(int fd) noexcept;

}  // namespace slip::hw

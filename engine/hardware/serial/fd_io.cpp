#include "engine/hardware/serial/fd_io.h"

#include <cerrno>
#include <chrono>
#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

namespace slip::hw {
namespace {

using Clock = std::chrono::steady_clock;

int RemainingMs(Clock::time_point deadline) noexcept {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(left);
}

Clock::time_point DeadlineAfter(double timeout_s) noexcept {
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(timeout_s * 1e6));
}

// 1 ready, 0 timeout, -1 error/hang-up.
int WaitFor(int fd, short events, Clock::time_point deadline) noexcept {
  for (;;) {
    pollfd p{fd, events, 0};
    const int n = poll(&p, 1, RemainingMs(deadline));
    if (n < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    if (n == 0) return 0;
    if (p.revents & (events)) return 1;
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) {
      errno = (p.revents & POLLNVAL) ? EBADF : EIO;
      return -1;
    }
    return 1;
  }
}

}  // namespace

int WaitReadable(int fd, double timeout_s) noexcept { return WaitFor(fd, POLLIN, DeadlineAfter(timeout_s)); }

long ReadWithTimeout(int fd, std::uint8_t* data, std::size_t size, double timeout_s) noexcept {
  const auto deadline = DeadlineAfter(timeout_s);
  for (;;) {
    const int ready = WaitFor(fd, POLLIN, deadline);
    if (ready <= 0) return ready;
    const ssize_t n = read(fd, data, size);
    if (n > 0) return static_cast<long>(n);
    if (n == 0) {
      errno = EIO;  // end of file: the other end is gone
      return -1;
    }
    if (errno == EINTR || errno == EAGAIN) {
      if (RemainingMs(deadline) == 0) return 0;
      continue;
    }
    return -1;
  }
}

bool WriteAll(int fd, const std::uint8_t* data, std::size_t size, double timeout_s) noexcept {
  const auto deadline = DeadlineAfter(timeout_s);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = write(fd, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
    const int ready = WaitFor(fd, POLLOUT, deadline);
    if (ready < 0) return false;
    if (ready == 0) {
      errno = ETIMEDOUT;
      return false;
    }
  }
  return true;
}

bool ConfigureRawTermios(int fd, unsigned baud_constant) noexcept {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return false;
  cfmakeraw(&t);
  t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, static_cast<speed_t>(baud_constant)) != 0) return false;
  if (cfsetospeed(&t, static_cast<speed_t>(baud_constant)) != 0) return false;
  return tcsetattr(fd, TCSANOW, &t) == 0;
}

bool RequestLowLatency(int fd) noexcept {
  serial_struct ss{};
  if (ioctl(fd, TIOCGSERIAL, &ss) != 0) return false;
  ss.flags |= ASYNC_LOW_LATENCY;
  return ioctl(fd, TIOCSSERIAL, &ss) == 0;
}

}  // namespace slip::hw

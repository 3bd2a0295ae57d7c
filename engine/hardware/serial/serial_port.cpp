#include "engine/hardware/serial/serial_port.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <termios.h>
#include <unistd.h>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/serial/fd_io.h"

namespace slip::hw {
namespace {

unsigned BaudConstant(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    default: return 0;
  }
}

}  // namespace

SerialPort::~SerialPort() { Close(); }

void SerialPort::Open(const std::string& path, int baud) {
  Close();
  const unsigned speed = BaudConstant(baud);
  if (speed == 0) {
    throw HardwareError("serial " + path + ": unsupported baud rate " + std::to_string(baud) +
                        " (use 9600, 19200, 38400, 57600, 115200 or 230400)");
  }
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    std::string hint;
    if (e == EACCES) hint = " (add yourself to the dialout group or install a udev rule)";
    throw HardwareError("serial " + path + ": open: " + std::strerror(e) + hint);
  }
  auto fail = [&](const std::string& what) {
    const int e = errno;
    close(fd);
    throw HardwareError("serial " + path + ": " + what + ": " + std::strerror(e));
  };
  if (!isatty(fd)) {
    close(fd);
    throw HardwareError("serial " + path + ": not a terminal device");
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK) {
      close(fd);
      throw HardwareError("serial " + path + ": held by another process");
    }
    fail("lock");
  }
  if (!ConfigureRawTermios(fd, speed)) fail("configure 8N1 raw");
  (void)RequestLowLatency(fd);
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  path_ = path;
}

void SerialPort::Close() noexcept {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
}

long SerialPort::Read(std::uint8_t* data, std::size_t size, double timeout_s) noexcept {
  if (fd_ < 0) {
    errno = EBADF;
    return -1;
  }
  return ReadWithTimeout(fd_, data, size, timeout_s);
}

bool SerialPort::Write(const std::uint8_t* data, std::size_t size, double timeout_s) noexcept {
  if (fd_ < 0) {
    errno = EBADF;
    return false;
  }
  return WriteAll(fd_, data, size, timeout_s);
}

}  // namespace slip::hw

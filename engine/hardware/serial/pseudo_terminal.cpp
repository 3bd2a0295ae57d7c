#include "engine/hardware/serial/pseudo_terminal.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/serial/fd_io.h"

namespace slip::hw {

PseudoTerminal::PseudoTerminal() {
  auto fail = [this](const char* what) {
    const int e = errno;
    Close();
    throw HardwareError(std::string("pseudo-terminal: ") + what + ": " + std::strerror(e));
  };
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_ < 0) fail("posix_openpt");
  if (grantpt(master_) != 0) fail("grantpt");
  if (unlockpt(master_) != 0) fail("unlockpt");
  char name[128];
  if (ptsname_r(master_, name, sizeof(name)) != 0) fail("ptsname");
  slave_path_ = name;
  slave_hold_ = open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave_hold_ < 0) fail("open slave");
  if (!ConfigureRawTermios(slave_hold_, B115200)) fail("configure raw");
  const int flags = fcntl(master_, F_GETFL);
  if (flags < 0 || fcntl(master_, F_SETFL, flags | O_NONBLOCK) != 0) fail("non-blocking master");
}

PseudoTerminal::~PseudoTerminal() { Close(); }

long PseudoTerminal::Read(std::uint8_t* data, std::size_t size, double timeout_s) noexcept {
  if (master_ < 0) {
    errno = EBADF;
    return -1;
  }
  return ReadWithTimeout(master_, data, size, timeout_s);
}

bool PseudoTerminal::Write(const std::uint8_t* data, std::size_t size, double timeout_s) noexcept {
  if (master_ < 0) {
    errno = EBADF;
    return false;
  }
  return WriteAll(master_, data, size, timeout_s);
}

long PseudoTerminal::PendingToClient() const noexcept {
  int queued = 0;
  if (slave_hold_ < 0 || ioctl(slave_hold_, FIONREAD, &queued) != 0) return -1;
  return queued;
}

void PseudoTerminal::Close() noexcept {
  if (slave_hold_ >= 0) {
    close(slave_hold_);
    slave_hold_ = -1;
  }
  if (master_ >= 0) {
    close(master_);
    master_ = -1;
  }
}

}  // namespace slip::hw

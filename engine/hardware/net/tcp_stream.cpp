#include "engine/hardware/net/tcp_stream.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <type_traits>
#include <utility>

#include "engine/hardware/hardware_links.h"

namespace slip::hw {
namespace {

using Clock = std::chrono::steady_clock;

int TimeoutMs(double timeout_s) {
  if (!(timeout_s > 0.0)) return 0;
  return static_cast<int>(std::ceil(std::fmin(timeout_s, 3.6e6) * 1e3));
}

// Waits for `events` on fd until `deadline`; 1 ready, 0 timeout, -1 error (errno set).
int WaitFor(int fd, short events, Clock::time_point deadline) {
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, left > 0 ? static_cast<int>(left) : 0);
    if (n > 0) return 1;
    if (n == 0) return 0;
    if (errno != EINTR) return -1;
  }
}

Clock::time_point Deadline(double timeout_s) { return Clock::now() + std::chrono::milliseconds(TimeoutMs(timeout_s)); }

const char* ErrnoText(int errnum, char* buf, std::size_t size) {
  // GNU strerror_r returns the message (maybe not in buf); XSI returns 0 and fills buf.
  auto r = strerror_r(errnum, buf, size);
  if constexpr (std::is_same_v<decltype(r), char*>) {
    return r;
  } else {
    return r == 0 ? buf : "unknown error";
  }
}

std::string Endpoint(const std::string& host, std::uint16_t port) { return host + ":" + std::to_string(port); }

}  // namespace

TcpStream::TcpStream(int fd, const char* peer) noexcept : fd_(fd) {
  std::snprintf(peer_, sizeof(peer_), "%s", peer);
}

TcpStream::~TcpStream() { Close(); }

TcpStream::TcpStream(TcpStream&& other) noexcept { *this = std::move(other); }

TcpStream& TcpStream::operator=(TcpStream&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = std::exchange(other.fd_, -1);
    std::memcpy(peer_, other.peer_, sizeof(peer_));
    std::memcpy(error_, other.error_, sizeof(error_));
  }
  return *this;
}

TcpStream TcpStream::Connect(const std::string& host, std::uint16_t port, double timeout_s) {
  const std::string where = "tcp " + Endpoint(host, port);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int gai = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (gai != 0 || found == nullptr) {
    throw HardwareError(where + ": cannot resolve host: " + ::gai_strerror(gai));
  }
  sockaddr_in addr{};
  std::memcpy(&addr, found->ai_addr, sizeof(addr));
  ::freeaddrinfo(found);

  char text[128];
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw HardwareError(where + ": socket: " + ErrnoText(errno, text, sizeof(text)));
  TcpStream stream(fd, Endpoint(host, port).c_str());
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    if (errno != EINPROGRESS) throw HardwareError(where + ": connect: " + ErrnoText(errno, text, sizeof(text)));
    const int ready = WaitFor(fd, POLLOUT, Deadline(timeout_s));
    if (ready == 0) throw HardwareError(where + ": connect: no answer within " + std::to_string(timeout_s) + " s");
    if (ready < 0) throw HardwareError(where + ": connect: " + ErrnoText(errno, text, sizeof(text)));
    int so_error = 0;
    socklen_t len = sizeof(so_error);
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (so_error != 0) throw HardwareError(where + ": connect: " + ErrnoText(so_error, text, sizeof(text)));
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  return stream;
}

void TcpStream::SetError(const char* what, int errnum) noexcept {
  char text[96];
  if (errnum == 0) {
    std::snprintf(error_, sizeof(error_), "tcp %s: %s", peer_, what);
  } else {
    std::snprintf(error_, sizeof(error_), "tcp %s: %s: %s", peer_, what, ErrnoText(errnum, text, sizeof(text)));
  }
}

std::ptrdiff_t TcpStream::ReadSome(void* buffer, std::size_t capacity, double timeout_s) noexcept {
  error_[0] = '\0';
  if (fd_ < 0) {
    SetError("not connected", 0);
    return -1;
  }
  const auto deadline = Deadline(timeout_s);
  while (true) {
    const ssize_t n = ::recv(fd_, buffer, capacity, 0);
    if (n > 0) return n;
    if (n == 0) {
      SetError("connection closed by peer", 0);
      return -1;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      SetError("recv", errno);
      return -1;
    }
    const int ready = WaitFor(fd_, POLLIN, deadline);
    if (ready == 0) return 0;
    if (ready < 0) {
      SetError("poll", errno);
      return -1;
    }
  }
}

bool TcpStream::WriteAll(const void* data, std::size_t size, double timeout_s) noexcept {
  error_[0] = '\0';
  if (fd_ < 0) {
    SetError("not connected", 0);
    return false;
  }
  const auto deadline = Deadline(timeout_s);
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd_, p, size, MSG_NOSIGNAL);
    if (n > 0) {
      p += n;
      size -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
      SetError("send", errno);
      return false;
    }
    const int ready = WaitFor(fd_, POLLOUT, deadline);
    if (ready == 0) {
      SetError("send: timed out (the peer does not read)", 0);
      return false;
    }
    if (ready < 0) {
      SetError("poll", errno);
      return false;
    }
  }
  return true;
}

void TcpStream::Close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

}  // namespace slip::hw

#include "engine/hardware/net/tcp_listener.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "engine/hardware/hardware_links.h"

namespace slip::hw {

TcpListener::~TcpListener() { Close(); }

TcpListener::TcpListener(TcpListener&& other) noexcept { *this = std::move(other); }

TcpListener& TcpListener::operator=(TcpListener&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = std::exchange(other.fd_, -1);
    port_ = other.port_;
    std::memcpy(error_, other.error_, sizeof(error_));
  }
  return *this;
}

TcpListener TcpListener::Bind(const std::string& address, std::uint16_t port) {
  const std::string where = "tcp listen " + address + ":" + std::to_string(port);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1) {
    throw HardwareError(where + ": not a numeric IPv4 address");
  }
  TcpListener listener;
  listener.fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listener.fd_ < 0) throw HardwareError(where + ": socket: " + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listener.fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(listener.fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    throw HardwareError(where + ": bind: " + std::strerror(errno));
  }
  if (::listen(listener.fd_, 16) != 0) throw HardwareError(where + ": listen: " + std::strerror(errno));
  sockaddr_in bound{};
  socklen_t len = sizeof(bound);
  ::getsockname(listener.fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  listener.port_ = ntohs(bound.sin_port);
  return listener;
}

bool TcpListener::Accept(TcpStream& out, double timeout_s) noexcept {
  error_[0] = '\0';
  if (fd_ < 0) {
    std::snprintf(error_, sizeof(error_), "tcp listen :%u: not listening", port_);
    return false;
  }
  pollfd p{fd_, POLLIN, 0};
  const int wait_ms = timeout_s > 0.0 ? static_cast<int>(std::ceil(std::fmin(timeout_s, 3.6e6) * 1e3)) : 0;
  const int n = ::poll(&p, 1, wait_ms);
  if (n == 0 || (n < 0 && errno == EINTR)) return false;
  if (n < 0) {
    std::snprintf(error_, sizeof(error_), "tcp listen :%u: poll: %s", port_, std::strerror(errno));
    return false;
  }
  sockaddr_in peer{};
  socklen_t len = sizeof(peer);
  const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR || errno == ECONNABORTED) return false;
    std::snprintf(error_, sizeof(error_), "tcp listen :%u: accept: %s", port_, std::strerror(errno));
    return false;
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  char ip[INET_ADDRSTRLEN] = "?";
  ::inet_ntop(AF_INET, &peer.sin_addr, ip, sizeof(ip));
  char name[64];
  std::snprintf(name, sizeof(name), "%s:%u", ip, ntohs(peer.sin_port));
  out = TcpStream(fd, name);
  return true;
}

void TcpListener::Close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

}  // namespace slip::hw

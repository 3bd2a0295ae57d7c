#include "engine/hardware/ur/ur_line_server.h"

#include <poll.h>

#include <atomic>
#include <thread>

#include "engine/hardware/net/tcp_listener.h"

namespace slip::hw {

struct UrLineServer::Impl {
  struct Client {
    int id = 0;
    int port_index = 0;
    TcpStream stream;
    std::string pending;
    bool closing = false;
  };

  std::vector<TcpListener> listeners;
  UrLineServerHandlers handlers;
  std::vector<std::unique_ptr<Client>> clients;
  std::thread thread;
  std::atomic<bool> stop{false};
  int next_id = 1;
  static constexpr std::size_t kMaxLine = 1 << 20;

  void Reply(Client& c, const std::optional<std::string>& line) {
    if (!line) return;
    const std::string text = *line + "\n";
    if (!c.stream.WriteAll(text.data(), text.size(), 1.0)) c.closing = true;
  }

  void Read(Client& c) {
    char buf[4096];
    while (!c.closing) {
      const std::ptrdiff_t n = c.stream.ReadSome(buf, sizeof(buf), 0.0);
      if (n == 0) return;
      if (n < 0) {
        c.closing = true;
        return;
      }
      c.pending.append(buf, static_cast<std::size_t>(n));
      std::size_t start = 0;
      std::size_t nl;
      while (!c.closing && (nl = c.pending.find('\n', start)) != std::string::npos) {
        std::string line = c.pending.substr(start, nl - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        start = nl + 1;
        bool close = false;
        Reply(c, handlers.on_line ? handlers.on_line(c.port_index, c.id, line, close) : std::nullopt);
        if (close) c.closing = true;
      }
      c.pending.erase(0, start);
      if (c.pending.size() > kMaxLine) c.closing = true;
    }
  }

  void Run() {
    std::vector<pollfd> fds;
    while (!stop.load()) {
      fds.clear();
      for (const TcpListener& l : listeners) fds.push_back(pollfd{l.fd(), POLLIN, 0});
      for (const auto& c : clients) fds.push_back(pollfd{c->stream.fd(), POLLIN, 0});
      ::poll(fds.data(), fds.size(), 50);
      const std::size_t polled = clients.size();
      for (std::size_t i = 0; i < listeners.size(); ++i) {
        TcpStream stream;
        while (listeners[i].Accept(stream, 0.0)) {
          auto c = std::make_unique<Client>();
          c->id = next_id++;
          c->port_index = static_cast<int>(i);
          c->stream = std::move(stream);
          Reply(*c, handlers.on_connect ? handlers.on_connect(c->port_index, c->id) : std::nullopt);
          clients.push_back(std::move(c));
        }
      }
      for (std::size_t i = 0; i < polled; ++i) {
        if (fds[listeners.size() + i].revents & (POLLIN | POLLHUP | POLLERR)) Read(*clients[i]);
      }
      for (auto it = clients.begin(); it != clients.end();) {
        if ((*it)->closing) {
          if (handlers.on_close) handlers.on_close((*it)->port_index, (*it)->id, (*it)->pending);
          it = clients.erase(it);
        } else {
          ++it;
        }
      }
    }
  }
};

UrLineServer::UrLineServer() : impl_(std::make_unique<Impl>()) {}
UrLineServer::~UrLineServer() { Stop(); }

void UrLineServer::Start(const std::string& address, const std::vector<std::uint16_t>& ports,
                         UrLineServerHandlers handlers) {
  impl_->listeners.clear();
  for (std::uint16_t port : ports) impl_->listeners.push_back(TcpListener::Bind(address, port));
  impl_->handlers = std::move(handlers);
  impl_->stop = false;
  impl_->thread = std::thread([this] { impl_->Run(); });
}

void UrLineServer::Stop() noexcept {
  impl_->stop = true;
  if (impl_->thread.joinable()) impl_->thread.join();
  impl_->clients.clear();
  for (TcpListener& l : impl_->listeners) l.Close();
}

std::uint16_t UrLineServer::port(int index) const noexcept {
  const auto i = static_cast<std::size_t>(index);
  return i < impl_->listeners.size() ? impl_->listeners[i].port() : 0;
}

}  // namespace slip::hw

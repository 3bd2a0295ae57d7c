#include "engine/hardware/robotiq/robotiq_urcap_server.h"

#include <sys/socket.h>

#include "engine/hardware/robotiq/robotiq_urcap_protocol.h"

namespace slip::hw {
namespace {

constexpr double kPollS = 0.02;
constexpr double kWriteTimeoutS = 1.0;

}  // namespace

RobotiqUrcapServer::RobotiqUrcapServer(GripperRegisterBank& bank, RobotiqUrcapServerConfig config) : bank_(bank) {
  if (config.port < 0 || config.port > 65535) {
    throw HardwareError("urcap server " + config.bind_address + ":" + std::to_string(config.port) + ": port outside 0..65535");
  }
  try {
    listener_ = TcpListener::Bind(config.bind_address, static_cast<std::uint16_t>(config.port));
  } catch (const HardwareError& e) {
    throw HardwareError(std::string("urcap server: ") + e.what());
  }
  port_ = listener_.port();
  accept_thread_ = std::thread([this] { AcceptLoop(); });
}

RobotiqUrcapServer::~RobotiqUrcapServer() { Stop(); }

void RobotiqUrcapServer::Stop() noexcept {
  stop_ = true;
  if (accept_thread_.joinable()) accept_thread_.join();
  for (auto& c : clients_) {
    if (c->stream.is_open()) shutdown(c->stream.fd(), SHUT_RDWR);  // wakes its thread
  }
  for (auto& c : clients_) {
    if (c->thread.joinable()) c->thread.join();
  }
  clients_.clear();
  listener_.Close();
}

UrcapServerCounters RobotiqUrcapServer::counters() const noexcept {
  return {connections_.load(), sets_.load(), gets_.load(), bad_lines_.load()};
}

void RobotiqUrcapServer::AcceptLoop() noexcept {
  while (!stop_.load()) {
    // clients that left: join their threads, close their sockets
    for (std::size_t i = 0; i < clients_.size();) {
      if (clients_[i]->done.load()) {
        clients_[i]->thread.join();
        clients_.erase(clients_.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
    }
    TcpStream s;
    if (!listener_.Accept(s, kPollS)) continue;
    try {
      auto client = std::make_unique<Client>();
      client->stream = std::move(s);
      Client& c = *client;
      clients_.push_back(std::move(client));
      c.thread = std::thread([this, &c] { ServeClient(c); });
      ++connections_;
    } catch (...) {
      // out of memory or threads: this client is dropped (its socket closes), the server goes on
      if (!clients_.empty() && !clients_.back()->thread.joinable()) clients_.pop_back();
    }
  }
}

void RobotiqUrcapServer::ServeClient(Client& client) noexcept {
  TcpStream* stream = &client.stream;
  UrcapLineSplitter splitter;
  char in[512];
  char out[4096];
  while (!stop_.load()) {
    const std::ptrdiff_t n = stream->ReadSome(in, sizeof(in), kPollS);
    if (n < 0) break;
    std::size_t used = 0;
    splitter.Feed(
        in, static_cast<std::size_t>(n),
        [&](std::string_view line) {
          std::size_t size = 0;
          const UrcapLineError e = AnswerUrcapLine(line, bank_, out + used, sizeof(out) - used, size);
          if (e != UrcapLineError::kNone) {
            ++bad_lines_;
            return;
          }
          (line.substr(0, 3) == "GET" ? gets_ : sets_)++;
          used += size;
        },
        [&](UrcapLineError) { ++bad_lines_; });
    // the answers to one read go out in one write (a client's batch of GETs reads them at once)
    if (used > 0 && !stream->WriteAll(out, used, kWriteTimeoutS)) break;
  }
  client.done = true;
}

}  // namespace slip::hw

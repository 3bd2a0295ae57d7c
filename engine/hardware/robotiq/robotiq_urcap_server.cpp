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
  {
    std::lock_guard<std::mutex> lock(clients_mutex_);
    for (auto& c : clients_) {
      if (c->is_open()) shutdown(c->fd(), SHUT_RDWR);  // wakes its thread
    }
  }
  for (auto& t : client_threads_) {
    if (t.joinable()) t.join();
  }
  client_threads_.clear();
  clients_.clear();
  listener_.Close();
}

UrcapServerCounters RobotiqUrcapServer::counters() const noexcept {
  return {connections_.load(), sets_.load(), gets_.load(), bad_lines_.load()};
}

void RobotiqUrcapServer::AcceptLoop() noexcept {
  while (!stop_.load()) {
    TcpStream s;
    if (!listener_.Accept(s, kPollS)) continue;
    try {
      auto stream = std::make_unique<TcpStream>(std::move(s));
      TcpStream* raw = stream.get();
      std::lock_guard<std::mutex> lock(clients_mutex_);
      clients_.push_back(std::move(stream));
      client_threads_.emplace_back([this, raw] { ServeClient(raw); });
      ++connections_;
    } catch (...) {
      // out of memory or threads: this client is dropped (its stream closes), the server goes on
    }
  }
}

void RobotiqUrcapServer::ServeClient(TcpStream* stream) noexcept {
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
  stream->Close();
}

}  // namespace slip::hw

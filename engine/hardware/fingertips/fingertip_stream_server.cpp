#include "engine/hardware/fingertips/fingertip_stream_server.h"

#include <algorithm>
#include <utility>

#include "engine/hardware/fingertips/fingertip_protocol.h"
#include "engine/hardware/hardware_links.h"

namespace slip::hw {
namespace {

constexpr double kReadPollS = 0.02;
constexpr double kWriteTimeoutS = 0.05;
// unread bytes beyond which a data set is dropped rather than queued (about eight sets)
constexpr long kMaxBacklogBytes = 8 * static_cast<long>(kFingertipSetBytes);

}  // namespace

FingertipStreamServer::FingertipStreamServer(FingertipStreamServerConfig config) : config_(std::move(config)) {
  if (config_.version.size() > kFingertipMaxData) {
    throw HardwareError("tactile server: version string longer than 60 bytes");
  }
  thread_ = std::thread([this] { Serve(); });
}

FingertipStreamServer::~FingertipStreamServer() { Stop(); }

void FingertipStreamServer::Stop() noexcept {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(write_mutex_);
  period_ms_ = 0;
  pty_.Close();
}

FingertipServerCounters FingertipStreamServer::counters() const noexcept {
  return {commands_.load(), bad_packets_.load(), sets_sent_.load(), sets_dropped_.load()};
}

void FingertipStreamServer::Publish(const TactileFrame& frame) noexcept {
  std::lock_guard<std::mutex> lock(write_mutex_);
  latest_ = frame;
  if (period_ms_.load() != 0) SendSet(frame);
}

void FingertipStreamServer::SendSet(const TactileFrame& frame) noexcept {
  if (!pty_.is_open()) return;
  const long backlog = pty_.PendingToClient();
  if (backlog < 0 || backlog > kMaxBacklogBytes) {
    ++sets_dropped_;
    return;
  }
  std::uint8_t out[kFingertipSetBytes];
  const std::size_t n = EncodeFingertipDataSet(frame, static_cast<std::uint8_t>(FingertipCommand::kAutosendSync), out);
  if (pty_.Write(out, n, kWriteTimeoutS)) {
    ++sets_sent_;
  } else {
    ++sets_dropped_;
  }
}

void FingertipStreamServer::Serve() noexcept {
  FingertipReframer reframer(false);  // the sensor does not check the crc8 either
  std::uint8_t buf[256];
  while (!stop_.load()) {
    const long n = pty_.Read(buf, sizeof(buf), kReadPollS);
    if (n < 0) return;
    reframer.Feed(
        buf, static_cast<std::size_t>(n),
        [&](const FingertipPacket& p) {
          std::lock_guard<std::mutex> lock(write_mutex_);
          switch (static_cast<FingertipCommand>(p.command)) {
            case FingertipCommand::kGetVersion: {
              std::uint8_t out[kFingertipMaxPacket];
              const std::size_t size = EncodeFingertipPacket(
                  p.command, reinterpret_cast<const std::uint8_t*>(config_.version.data()), config_.version.size(), out);
              (void)pty_.Write(out, size, kWriteTimeoutS);
              ++commands_;
              return;
            }
            case FingertipCommand::kAutosendSync:
            case FingertipCommand::kAutosendAsync:
              if (p.length != 1) break;
              period_ms_ = p.data[0];
              ++commands_;
              return;
            case FingertipCommand::kReadSensors:
              if (p.length != 0) break;
              {
                std::uint8_t out[kFingertipSetBytes];
                const std::size_t size = EncodeFingertipDataSet(latest_, p.command, out);
                (void)pty_.Write(out, size, kWriteTimeoutS);
              }
              ++commands_;
              return;
            case FingertipCommand::kEnterBootloader:
              break;
          }
          ++bad_packets_;
        },
        [&](FingertipFrameEvent) { ++bad_packets_; });
  }
}

}  // namespace slip::hw

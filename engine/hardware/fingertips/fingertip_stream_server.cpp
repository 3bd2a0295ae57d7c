#include "engine/hardware/fingertips/fingertip_stream_server.h"

#include <algorithm>
#include <utility>

#include "engine/hardware/fingertips/fingertip_protocol.h"
#include "engine/hardware/hardware_links.h"

namespace slip::hw {
namespace {

constexpr double kReadPollS = 0.02;
constexpr double kWriteTimeoutS = 0.05;
constexpr int kMaxFramePeriodMs = 64;
// the bytes of the largest frame: the statics and kMaxFramePeriodMs dynamic packets
constexpr std::size_t kMaxFrameBytes = kFingertipSetBytes + (kMaxFramePeriodMs - 1) * kFingertipDynamicPacketBytes;
// unread bytes beyond which a frame is dropped rather than queued (about eight frames)
constexpr long kMaxBacklogFrames = 8;

}  // namespace

FingertipStreamServer::FingertipStreamServer(FingertipStreamServerConfig config) : config_(std::move(config)) {
  if (config_.version.size() > kFingertipMaxData) {
    throw HardwareError("tactile server: version string longer than 60 bytes");
  }
  if (config_.frame_period_ms < 1 || config_.frame_period_ms > kMaxFramePeriodMs) {
    throw HardwareError("tactile server: frame period " + std::to_string(config_.frame_period_ms) + " ms outside 1.." +
                        std::to_string(kMaxFramePeriodMs));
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
  return {commands_.load(), bad_packets_.load(), sets_sent_.load(), frames_sent_.load(), frames_dropped_.load()};
}

int FingertipStreamServer::sets_per_frame() const noexcept {
  const int period = period_ms_.load();
  return period > 0 ? std::max(1, config_.frame_period_ms / period) : 1;
}

bool FingertipStreamServer::Publish(const TactileFrame& frame) noexcept {
  std::lock_guard<std::mutex> lock(write_mutex_);
  latest_ = frame;
  return period_ms_.load() != 0 && SendFrame(frame);
}

bool FingertipStreamServer::SendFrame(const TactileFrame& frame) noexcept {
  if (!pty_.is_open()) return false;
  const int sets = sets_per_frame();
  const std::size_t frame_bytes = kFingertipSetBytes + static_cast<std::size_t>(sets - 1) * kFingertipDynamicPacketBytes;
  const long backlog = pty_.PendingToClient();
  if (backlog < 0 || backlog > kMaxBacklogFrames * static_cast<long>(frame_bytes)) {
    ++frames_dropped_;
    return false;
  }
  // the statics and the first set (dynamic 0), the sets between, the last set with the peak
  constexpr auto kCommand = static_cast<std::uint8_t>(FingertipCommand::kAutosendSync);
  std::uint8_t out[kMaxFrameBytes];
  TactileFrame quiet = frame;
  quiet.d = {};
  std::size_t n = 0;
  if (sets == 1) {
    n = EncodeFingertipDataSet(frame, kCommand, out);
  } else {
    n = EncodeFingertipDataSet(quiet, kCommand, out);
    for (int k = 1; k < sets; ++k) n += EncodeFingertipDynamicPacket((k + 1 == sets ? frame : quiet).d, kCommand, out + n);
  }
  if (pty_.Write(out, n, kWriteTimeoutS)) {
    sets_sent_ += static_cast<std::uint64_t>(sets);
    ++frames_sent_;
    return true;
  }
  ++frames_dropped_;
  return false;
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

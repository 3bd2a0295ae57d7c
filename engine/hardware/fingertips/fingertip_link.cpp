#include "engine/hardware/fingertips/fingertip_link.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "engine/hardware/fingertips/fingertip_protocol.h"

namespace slip::hw {
namespace {

constexpr double kWriteTimeoutS = 0.5;
constexpr double kReadPollS = 0.02;

double SteadyNow() noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <std::size_t N>
void SetReason(std::array<char, N>& out, const char* fmt, const char* a, const char* b) noexcept {
  std::snprintf(out.data(), N, fmt, a, b);
}

}  // namespace

FingertipLink::FingertipLink(FingertipLinkConfig config) : config_(std::move(config)) {}

FingertipLink::~FingertipLink() { Disconnect(); }

void FingertipLink::Connect() {
  Disconnect();
  const std::string& dev = config_.device;
  if (config_.autosend_period_ms < 1 || config_.autosend_period_ms > 255) {
    throw HardwareError("tactile " + dev + ": autosend period " + std::to_string(config_.autosend_period_ms) +
                        " ms outside 1..255");
  }
  try {
    port_.Open(dev);
  } catch (const HardwareError& e) {
    throw HardwareError(std::string("tactile: ") + e.what());
  }
  std::uint8_t out[kFingertipMaxPacket];
  auto send = [&](FingertipCommand command, const std::uint8_t* data, std::size_t size) {
    const std::size_t n = EncodeFingertipPacket(static_cast<std::uint8_t>(command), data, size, out);
    if (!port_.Write(out, n, kWriteTimeoutS)) {
      const int e = errno;
      stop_ = true;
      if (reader_.joinable()) reader_.join();
      port_.Close();
      throw HardwareError("tactile " + dev + ": write: " + std::strerror(e));
    }
  };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = TactileFrame{};
    peak_ = {};
    sets_ = sets_taken_ = packets_ = bad_packets_ = 0;
    failed_ = false;
    have_version_ = false;
    reader_reason_[0] = '\0';
  }
  reason_[0] = '\0';
  version_.clear();
  stop_ = false;
  reader_ = std::thread([this] { ReadLoop(); });
  // a stream left running by an earlier client would bury the version reply: stop it first
  const std::uint8_t stop = 0;
  send(FingertipCommand::kAutosendSync, &stop, 1);
  send(FingertipCommand::kGetVersion, nullptr, 0);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<long long>(config_.version_timeout_s * 1e6));
  std::string problem;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (failed_) {
        problem = reader_reason_.data();
        break;
      }
      if (have_version_) break;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      char secs[32];
      std::snprintf(secs, sizeof(secs), "%.1f", config_.version_timeout_s);
      problem = "tactile " + dev + ": no reply to GET_VERSION within " + secs +
                " s (not the fingertips' hub, or it is not powered)";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (!problem.empty()) {
    stop_ = true;
    reader_.join();
    port_.Close();
    throw HardwareError(problem);
  }
  const auto period = static_cast<std::uint8_t>(config_.autosend_period_ms);
  send(FingertipCommand::kAutosendSync, &period, 1);
}

void FingertipLink::Disconnect() noexcept {
  stop_ = true;
  if (reader_.joinable()) reader_.join();
  if (port_.is_open()) {
    bool failed;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      failed = failed_;
    }
    if (!failed) {
      std::uint8_t out[kFingertipMaxPacket];
      const std::uint8_t stop = 0;
      const std::size_t n = EncodeFingertipPacket(static_cast<std::uint8_t>(FingertipCommand::kAutosendSync), &stop, 1, out);
      (void)port_.Write(out, n, kWriteTimeoutS);
    }
    port_.Close();
  }
}

void FingertipLink::ReadLoop() noexcept {
  FingertipReframer reframer(config_.check_crc);
  FingertipSetAssembler assembler;
  FingertipRecords records;
  std::uint8_t buf[512];
  const char* dev = config_.device.c_str();
  while (!stop_.load()) {
    const long n = port_.Read(buf, sizeof(buf), kReadPollS);
    if (n < 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      failed_ = true;
      SetReason(reader_reason_, "tactile %s: device gone (%s)", dev, std::strerror(errno));
      return;
    }
    reframer.Feed(
        buf, static_cast<std::size_t>(n),
        [&](const FingertipPacket& p) {
          if (p.command == static_cast<std::uint8_t>(FingertipCommand::kGetVersion)) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!have_version_) version_.assign(reinterpret_cast<const char*>(p.data.data()), p.length);
            have_version_ = true;
            return;
          }
          const FingertipRecordError err = ParseFingertipRecords(p, records);
          const bool complete = assembler.Apply(records);
          const double now = SteadyNow();
          std::lock_guard<std::mutex> lock(mutex_);
          ++packets_;
          if (err != FingertipRecordError::kNone) ++bad_packets_;
          if (!complete) return;
          latest_ = assembler.frame();
          latest_.time = now;
          const bool first = sets_ == sets_taken_;
          for (std::size_t f = 0; f < peak_.size(); ++f) {
            const int d = latest_.d[f];
            if (first || std::abs(d) > std::abs(static_cast<int>(peak_[f]))) peak_[f] = latest_.d[f];
          }
          ++sets_;
        },
        [&](FingertipFrameEvent) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++bad_packets_;
        });
  }
}

bool FingertipLink::Latest(TactileFrame& frame, bool& fresh) noexcept {
  fresh = false;
  std::lock_guard<std::mutex> lock(mutex_);
  if (failed_) {
    std::memcpy(reason_.data(), reader_reason_.data(), reason_.size());
    return false;
  }
  if (!port_.is_open()) {
    SetReason(reason_, "tactile %s: not connected%s", config_.device.c_str(), "");
    return false;
  }
  if (sets_ == 0) return true;
  frame = latest_;
  if (sets_ != sets_taken_) {
    fresh = true;
    frame.d = peak_;
    sets_taken_ = sets_;
  }
  return true;
}

FingertipLinkCounters FingertipLink::counters() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return {packets_, sets_, bad_packets_};
}

}  // namespace slip::hw

#include "engine/hardware/fingertips/fingertip_link.h"

#include <cerrno>
#include <chrono>
#include <cmath>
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
  const double sets = 1000.0 / (config_.frame_rate_hz * config_.autosend_period_ms);
  const long long whole = std::llround(sets);
  if (!(config_.frame_rate_hz > 0.0) || whole < 1 || std::abs(sets - static_cast<double>(whole)) > 1e-6) {
    char why[160];
    std::snprintf(why, sizeof(why), "frame rate %g Hz is not a whole number of %d ms AUTOSEND periods",
                  config_.frame_rate_hz, config_.autosend_period_ms);
    throw HardwareError("tactile " + dev + ": " + why);
  }
  if (config_.max_queued_frames < 1 || config_.max_queued_frames > kQueueCapacity) {
    throw HardwareError("tactile " + dev + ": max_queued_frames " + std::to_string(config_.max_queued_frames) +
                        " outside 1.." + std::to_string(kQueueCapacity));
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
    sets_per_frame_ = static_cast<int>(whole);
    queue_limit_ = config_.max_queued_frames;
    head_ = queued_ = 0;
    latest_ = TactileFrame{};
    have_latest_ = false;
    peak_ = {};
    pending_sets_ = 0;
    sets_ = frames_ = frames_dropped_ = packets_ = bad_packets_ = 0;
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
          if (complete) AddSet(assembler.frame(), now);
        },
        [&](FingertipFrameEvent) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++bad_packets_;
        });
  }
}

void FingertipLink::AddSet(const TactileFrame& set, double now) noexcept {
  for (std::size_t f = 0; f < peak_.size(); ++f) {
    const int d = set.d[f];
    if (pending_sets_ == 0 || std::abs(d) > std::abs(static_cast<int>(peak_[f]))) peak_[f] = set.d[f];
  }
  ++sets_;
  if (++pending_sets_ < sets_per_frame_) return;
  pending_sets_ = 0;
  if (queued_ == queue_limit_) {  // the caller fell behind: drop the oldest
    head_ = (head_ + 1) % kQueueCapacity;
    --queued_;
    ++frames_dropped_;
  }
  TactileFrame& out = queue_[static_cast<std::size_t>((head_ + queued_) % kQueueCapacity)];
  out = set;
  out.d = peak_;
  out.time = now;
  ++queued_;
  ++frames_;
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
  if (queued_ > 0) {
    latest_ = queue_[static_cast<std::size_t>(head_)];
    head_ = (head_ + 1) % kQueueCapacity;
    --queued_;
    have_latest_ = true;
    fresh = true;
  }
  if (have_latest_) frame = latest_;
  return true;
}

FingertipLinkCounters FingertipLink::counters() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return {packets_, sets_, bad_packets_, frames_, frames_dropped_};
}

}  // namespace slip::hw

#pragma once
// The Robotiq tactile fingertips (TSF-85) over their USB serial link: GET_VERSION, then AUTOSEND;
// a reader thread re-frames the packet stream and keeps the latest complete data set (both
// fingers' static taxels, zero-order hold, and the dynamic value of largest magnitude since the
// previous Latest) stamped with the host's steady clock. A stalled stream is the caller's to
// detect: Latest then keeps returning fresh = false.

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/serial/serial_port.h"

namespace slip::hw {

struct FingertipLinkConfig {
  std::string device;             ///< serial device, e.g. /dev/rq_tsf85_0 (or a serve pseudo-terminal)
  int autosend_period_ms = 1;     ///< AUTOSEND period [ms] 1..255 (the sensor streams at up to 1 kHz)
  double version_timeout_s = 2.0; ///< [s] Connect waits this long for the GET_VERSION reply
  bool check_crc = false;         ///< drop packets whose crc8 is wrong (Robotiq's SDKs never check it)
  /// [Hz] frames Latest delivers; each merges 1000 / (frame_rate_hz * autosend_period_ms) data sets
  /// (the frame period must be a whole number of AUTOSEND periods)
  double frame_rate_hz = 100.0;
  /// frames kept for Latest; when more are waiting the oldest is dropped (counted), so a caller
  /// that reads slower than the frame rate lags by at most this many frames
  int max_queued_frames = 4;
};

/// What the reader has seen (for tests and the bridge's log).
struct FingertipLinkCounters {
  std::uint64_t packets = 0;      ///< well-formed packets
  std::uint64_t data_sets = 0;    ///< complete data sets (closed by a dynamic record)
  std::uint64_t bad_packets = 0;  ///< packets dropped or cut short (bad length, crc, record)
  std::uint64_t frames = 0;       ///< frames completed (sets_per_frame data sets each)
  std::uint64_t frames_dropped = 0;  ///< frames dropped unread (more than max_queued_frames waiting)
};

class FingertipLink : public TactileLink {
 public:
  explicit FingertipLink(FingertipLinkConfig config);
  ~FingertipLink() override;
  FingertipLink(const FingertipLink&) = delete;
  FingertipLink& operator=(const FingertipLink&) = delete;

  /// Opens the device, asks its version, starts AUTOSEND and the reader. Throws HardwareError
  /// "tactile DEVICE: problem" (no device, no version reply, a frame rate that is not a whole
  /// number of AUTOSEND periods).
  void Connect() override;
  /// AUTOSEND 0, stops the reader, closes the device.
  void Disconnect() noexcept override;
  /// The oldest frame not handed out yet (fresh = true), else the latest handed out (fresh = false).
  bool Latest(TactileFrame& frame, bool& fresh) noexcept override;
  const char* failure_reason() const noexcept override { return reason_.data(); }

  /// The firmware's version string from GET_VERSION (after Connect).
  const std::string& firmware_version() const noexcept { return version_; }
  FingertipLinkCounters counters() const noexcept;
  /// Data sets merged into one frame (after Connect).
  int sets_per_frame() const noexcept { return sets_per_frame_; }

 private:
  void ReadLoop() noexcept;
  /// One complete data set into the frame being built; queues the frame when it is complete.
  void AddSet(const TactileFrame& set, double now) noexcept;  // holds mutex_

  static constexpr int kQueueCapacity = 64;

  FingertipLinkConfig config_;
  SerialPort port_;
  std::string version_;  // written by the reader before have_version_, read after Connect
  std::thread reader_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;  // guards everything below
  int sets_per_frame_ = 1;
  int queue_limit_ = 4;
  std::array<TactileFrame, kQueueCapacity> queue_{};  // frames not handed out yet, oldest at head_
  int head_ = 0;
  int queued_ = 0;
  TactileFrame latest_{};      // the latest frame handed out
  bool have_latest_ = false;
  std::array<std::int16_t, kTactilePads> peak_{};  // of the frame being built
  int pending_sets_ = 0;       // data sets in the frame being built
  std::uint64_t sets_ = 0;
  std::uint64_t frames_ = 0;
  std::uint64_t frames_dropped_ = 0;
  std::uint64_t packets_ = 0;
  std::uint64_t bad_packets_ = 0;
  bool failed_ = false;
  bool have_version_ = false;
  std::array<char, 256> reader_reason_{};
  std::array<char, 256> reason_{};
};

}  // namespace slip::hw

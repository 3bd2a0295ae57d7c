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
};

/// What the reader has seen (for tests and the bridge's log).
struct FingertipLinkCounters {
  std::uint64_t packets = 0;      ///< well-formed packets
  std::uint64_t data_sets = 0;    ///< complete data sets (closed by a dynamic record)
  std::uint64_t bad_packets = 0;  ///< packets dropped or cut short (bad length, crc, record)
};

class FingertipLink : public TactileLink {
 public:
  explicit FingertipLink(FingertipLinkConfig config);
  ~FingertipLink() override;
  FingertipLink(const FingertipLink&) = delete;
  FingertipLink& operator=(const FingertipLink&) = delete;

  /// Opens the device, asks its version, starts AUTOSEND and the reader. Throws HardwareError
  /// "tactile DEVICE: problem" (no device, no version reply).
  void Connect() override;
  /// AUTOSEND 0, stops the reader, closes the device.
  void Disconnect() noexcept override;
  bool Latest(TactileFrame& frame, bool& fresh) noexcept override;
  const char* failure_reason() const noexcept override { return reason_.data(); }

  /// The firmware's version string from GET_VERSION (after Connect).
  const std::string& firmware_version() const noexcept { return version_; }
  FingertipLinkCounters counters() const noexcept;

 private:
  void ReadLoop() noexcept;

  FingertipLinkConfig config_;
  SerialPort port_;
  std::string version_;  // written by the reader before have_version_, read after Connect
  std::thread reader_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;  // guards everything below
  TactileFrame latest_{};
  std::array<std::int16_t, 2> peak_{};
  std::uint64_t sets_ = 0;
  std::uint64_t sets_taken_ = 0;
  std::uint64_t packets_ = 0;
  std::uint64_t bad_packets_ = 0;
  bool failed_ = false;
  bool have_version_ = false;
  std::array<char, 256> reader_reason_{};
  std::array<char, 256> reason_{};
};

}  // namespace slip::hw

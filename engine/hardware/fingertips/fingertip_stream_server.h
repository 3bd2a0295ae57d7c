#pragma once
// The simulated fingertips behind their USB serial protocol on a pseudo-terminal: a client opens
// device_path() as if it were the sensor hub. It answers GET_VERSION, AUTOSEND (start with a
// period, 0 stops) and READ_SENSORS (one data set of the latest frame); while AUTOSEND is on,
// each Publish sends the frame as the sensor's data sets of one frame period at the AUTOSEND
// period (10 sets for a 10 ms frame at 1 ms): a static record per finger, then one packet with
// both dynamic records per set, each closing a set. The frame's dynamic value is its peak: the
// last set carries it, the sets before it read 0, so a client taking the peak over the frame's
// sets gets the frame back. The simulation loop calls Publish once per tactile frame.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "engine/core/tactile_frame.h"
#include "engine/hardware/serial/pseudo_terminal.h"

namespace slip::hw {

struct FingertipStreamServerConfig {
  std::string version = "slipsim-tsf85 1.0.6";  ///< GET_VERSION reply (ASCII, at most 60 bytes)
  int frame_period_ms = 10;  ///< [ms] the simulation's tactile frame period, 1..64 (one Publish each)
};

struct FingertipServerCounters {
  std::uint64_t commands = 0;     ///< well-formed command packets handled
  std::uint64_t bad_packets = 0;  ///< packets dropped (bad length, crc, unknown command)
  std::uint64_t sets_sent = 0;    ///< data sets written to the client
  std::uint64_t frames_sent = 0;  ///< frames written to the client (sets_per_frame() sets each)
  std::uint64_t frames_dropped = 0; ///< frames the client did not take in time (nobody reading)
};

class FingertipStreamServer {
 public:
  /// Opens the pseudo-terminal and starts answering commands. Throws HardwareError.
  explicit FingertipStreamServer(FingertipStreamServerConfig config = {});
  ~FingertipStreamServer();
  FingertipStreamServer(const FingertipStreamServer&) = delete;
  FingertipStreamServer& operator=(const FingertipStreamServer&) = delete;

  const std::string& device_path() const noexcept { return pty_.slave_path(); }
  /// Keeps `frame` as the latest and, while AUTOSEND is on, sends it (true; false when no client
  /// streams or the frame was dropped). noexcept, allocation-free.
  bool Publish(const TactileFrame& frame) noexcept;
  /// True while a client has AUTOSEND on.
  bool streaming() const noexcept { return period_ms_.load() != 0; }
  /// The AUTOSEND period the client asked for [ms] (0 = stopped); the stream follows Publish.
  int autosend_period_ms() const noexcept { return period_ms_.load(); }
  /// Data sets one Publish sends at the current AUTOSEND period: frame_period_ms / period, at least 1.
  int sets_per_frame() const noexcept;
  FingertipServerCounters counters() const noexcept;
  /// Stops and closes the pseudo-terminal: the client sees the device go away.
  void Stop() noexcept;

 private:
  void Serve() noexcept;
  bool SendFrame(const TactileFrame& frame) noexcept;  // holds write_mutex_

  FingertipStreamServerConfig config_;
  PseudoTerminal pty_;
  std::atomic<bool> stop_{false};
  std::atomic<int> period_ms_{0};
  std::atomic<std::uint64_t> commands_{0}, bad_packets_{0}, sets_sent_{0}, frames_sent_{0}, frames_dropped_{0};
  std::mutex write_mutex_;  // one writer at a time on the master; guards latest_
  TactileFrame latest_{};
  std::thread thread_;
};

}  // namespace slip::hw

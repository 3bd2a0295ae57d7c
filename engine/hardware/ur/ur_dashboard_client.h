#pragma once
// A client of the UR dashboard server (TCP 29999): one command line, one reply line. The typed calls
// check the controller's exact reply and throw HardwareError with its words otherwise. Connect-time
// use only (it allocates).

#include <cstdint>
#include <string>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/net/tcp_stream.h"

namespace slip::hw {

class UrDashboardClient {
 public:
  /// Connects and checks the welcome line. Throws HardwareError.
  void Connect(const std::string& host, std::uint16_t port, double timeout_s);
  void Close() noexcept;

  /// Sends `command` and returns the reply line (without its newline). Throws on timeout or a closed link.
  std::string Command(const std::string& command);

  UrRobotMode RobotMode();
  UrSafetyMode SafetyMode();
  void PowerOn();
  void PowerOff();
  void BrakeRelease();
  void Play();
  void Stop();
  void CloseSafetyPopup();
  /// Throws with the controller's words when it refuses (e.g. within 5 s of the stop).
  void UnlockProtectiveStop();
  bool ProgramRunning();

 private:
  void Expect(const std::string& command, std::string_view reply);
  std::string where() const;

  TcpStream stream_;
  std::string host_;
  std::uint16_t port_ = 0;
  double timeout_s_ = 2.0;
  std::string pending_;
};

}  // namespace slip::hw

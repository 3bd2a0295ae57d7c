#pragma once
// The 2F-85 through the Robotiq URCap's socket on the UR controller (TCP 63352): one SET line
// per request (`SET POS p SPE s FOR f GTO g ACT a` -> `ack`), one batch of GETs per status read
// (STA, OBJ, FLT, PRE, POS, GTO, ACT answered `VAR n` each).

#include <array>
#include <cstddef>
#include <string>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/net/tcp_stream.h"
#include "engine/hardware/robotiq/robotiq_urcap_protocol.h"

namespace slip::hw {

struct RobotiqUrcapLinkConfig {
  std::string host = "127.0.0.1";     ///< the UR controller's IPv4 address
  int port = 63352;                   ///< the URCap's gripper socket
  double timeout_s = 0.5;             ///< [s] connect, and each request's full reply
  double activation_timeout_s = 10.0; ///< [s] Connect waits this long for STA 3
};

class RobotiqUrcapLink : public GripperLink {
 public:
  explicit RobotiqUrcapLink(RobotiqUrcapLinkConfig config);
  ~RobotiqUrcapLink() override;
  RobotiqUrcapLink(const RobotiqUrcapLink&) = delete;
  RobotiqUrcapLink& operator=(const RobotiqUrcapLink&) = delete;

  /// Connects; if STA is not 3, sets ACT 0 then ACT 1 and waits for STA 3. Throws HardwareError
  /// "gripper urcap HOST:PORT: problem".
  void Connect() override;
  void Disconnect() noexcept override;
  bool WriteRequest(const RobotiqGripperRequest& request) noexcept override;
  bool ReadStatus(RobotiqGripperStatus& out) noexcept override;
  const char* failure_reason() const noexcept override { return reason_.data(); }

 private:
  bool SendAndAwaitAck(const char* line, std::size_t size, const char* what) noexcept;
  void Fail(const char* what, const char* why) noexcept;

  RobotiqUrcapLinkConfig config_;
  TcpStream stream_;
  UrcapLineSplitter splitter_;
  bool failed_ = false;
  std::array<char, 256> reason_{};
};

}  // namespace slip::hw

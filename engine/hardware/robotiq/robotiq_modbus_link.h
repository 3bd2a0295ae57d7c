#pragma once
// The 2F-85 over Modbus RTU on a USB RS-485 adapter, through libmodbus: FC16 writes the request
// registers at 0x03E8, FC04 reads the status registers at 0x07D0 (slave 9, 115200 8N1).

#include <array>
#include <string>

#include "engine/hardware/hardware_links.h"

struct _modbus;

namespace slip::hw {

struct RobotiqModbusLinkConfig {
  std::string device;                 ///< serial device, e.g. /dev/ttyUSB0 (or a serve pseudo-terminal)
  int slave_id = 9;                   ///< the gripper's Modbus address
  int baud = 115200;                  ///< [bit/s]
  double response_timeout_s = 0.2;    ///< [s] one request's reply
  int retries = 1;                    ///< extra tries of a request that timed out or failed its CRC
  double activation_timeout_s = 10.0; ///< [s] Connect waits this long for gSTA == 3
};

class RobotiqModbusLink : public GripperLink {
 public:
  explicit RobotiqModbusLink(RobotiqModbusLinkConfig config);
  ~RobotiqModbusLink() override;
  RobotiqModbusLink(const RobotiqModbusLink&) = delete;
  RobotiqModbusLink& operator=(const RobotiqModbusLink&) = delete;

  /// Opens the device, reads the status; if the gripper is not active, clears rACT, sets it, and
  /// waits for gSTA == 3. Throws HardwareError "gripper modbus DEVICE: problem".
  void Connect() override;
  void Disconnect() noexcept override;
  bool WriteRequest(const RobotiqGripperRequest& request) noexcept override;
  bool ReadStatus(RobotiqGripperStatus& out) noexcept override;
  const char* failure_reason() const noexcept override { return reason_.data(); }

 private:
  bool Transact(bool write, const RobotiqGripperRequest* request, RobotiqGripperStatus* status) noexcept;
  void Fail(const char* what, int err) noexcept;

  RobotiqModbusLinkConfig config_;
  _modbus* ctx_ = nullptr;
  bool failed_ = false;
  std::array<char, 256> reason_{};
};

}  // namespace slip::hw

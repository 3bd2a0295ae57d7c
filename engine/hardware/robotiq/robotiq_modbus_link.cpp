#include "engine/hardware/robotiq/robotiq_modbus_link.h"

#include <modbus.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <utility>

#include "engine/hardware/robotiq/robotiq_register_codec.h"
#include "engine/hardware/serial/fd_io.h"

namespace slip::hw {
namespace {

constexpr int kRegisters = static_cast<int>(kRobotiqRegisterBytes / 2);
constexpr double kActivationPollS = 0.05;

}  // namespace

RobotiqModbusLink::RobotiqModbusLink(RobotiqModbusLinkConfig config) : config_(std::move(config)) {}

RobotiqModbusLink::~RobotiqModbusLink() { Disconnect(); }

void RobotiqModbusLink::Fail(const char* what, int err) noexcept {
  failed_ = true;
  std::snprintf(reason_.data(), reason_.size(), "gripper modbus %s: %s: %s", config_.device.c_str(), what,
                modbus_strerror(err));
}

bool RobotiqModbusLink::Transact(bool write, const RobotiqGripperRequest* request, RobotiqGripperStatus* status) noexcept {
  std::uint16_t regs[kRegisters];
  std::uint8_t bytes[kRobotiqRegisterBytes];
  if (write) {
    PackRobotiqRequest(*request, bytes);
    RobotiqBytesToRegisters(bytes, kRegisters, regs);
  }
  int err = 0;
  for (int attempt = 0; attempt <= config_.retries; ++attempt) {
    const int rc = write ? modbus_write_registers(ctx_, kRobotiqRequestRegister, kRegisters, regs)
                         : modbus_read_input_registers(ctx_, kRobotiqStatusRegister, kRegisters, regs);
    if (rc == kRegisters) {
      if (!write) {
        RobotiqRegistersToBytes(regs, kRegisters, bytes);
        *status = UnpackRobotiqStatus(bytes);
      }
      return true;
    }
    err = errno;
    // a device that went away does not come back on a retry
    if (err == EIO || err == EBADF || err == ENXIO || err == ENODEV) break;
    modbus_flush(ctx_);
  }
  Fail(write ? "write request (FC16 at 0x03E8)" : "read status (FC04 at 0x07D0)", err);
  return false;
}

void RobotiqModbusLink::Connect() {
  Disconnect();
  const std::string where = "gripper modbus " + config_.device + ": ";
  ctx_ = modbus_new_rtu(config_.device.c_str(), config_.baud, 'N', 8, 1);
  if (ctx_ == nullptr) throw HardwareError(where + "cannot set up RTU: " + modbus_strerror(errno));
  if (modbus_set_slave(ctx_, config_.slave_id) != 0) {
    const int e = errno;
    Disconnect();
    throw HardwareError(where + "slave id " + std::to_string(config_.slave_id) + ": " + modbus_strerror(e));
  }
  const double t = config_.response_timeout_s;
  modbus_set_response_timeout(ctx_, static_cast<std::uint32_t>(t),
                              static_cast<std::uint32_t>(std::fmod(t, 1.0) * 1e6));
  if (modbus_connect(ctx_) != 0) {
    const int e = errno;
    Disconnect();
    throw HardwareError(where + "open: " + modbus_strerror(e));
  }
  // an FTDI RS-485 adapter otherwise holds each reply up to 16 ms
  (void)RequestLowLatency(modbus_get_socket(ctx_));
  failed_ = false;
  reason_[0] = '\0';
  RobotiqGripperStatus status;
  if (!ReadStatus(status)) {
    const std::string why = reason_.data();
    Disconnect();
    throw HardwareError(why + " (no reply from slave " + std::to_string(config_.slave_id) +
                        ": wiring, power, baud rate or slave id)");
  }
  if (status.g_act == 1 && status.g_sta == 3) return;
  // activation: clear rACT (resets faults), then set it; the gripper opens and closes fully once
  RobotiqGripperRequest request;
  request.r_act = 0;
  request.r_gto = 0;
  bool ok = WriteRequest(request);
  request.r_act = 1;
  ok = ok && WriteRequest(request);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<long long>(config_.activation_timeout_s * 1e6));
  while (ok && ReadStatus(status)) {
    if (status.g_act == 1 && status.g_sta == 3) return;
    if (std::chrono::steady_clock::now() >= deadline) {
      char msg[160];
      std::snprintf(msg, sizeof(msg), "activation did not complete within %.1f s (gSTA %u, gFLT 0x%02X)",
                    config_.activation_timeout_s, unsigned{status.g_sta}, unsigned{status.g_flt});
      Disconnect();
      throw HardwareError(where + msg);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(kActivationPollS));
  }
  const std::string why = reason_.data();
  Disconnect();
  throw HardwareError(why);
}

void RobotiqModbusLink::Disconnect() noexcept {
  if (ctx_ != nullptr) {
    modbus_close(ctx_);
    modbus_free(ctx_);
    ctx_ = nullptr;
  }
}

bool RobotiqModbusLink::WriteRequest(const RobotiqGripperRequest& request) noexcept {
  if (failed_) return false;
  if (ctx_ == nullptr) {
    std::snprintf(reason_.data(), reason_.size(), "gripper modbus %s: not connected", config_.device.c_str());
    return false;
  }
  return Transact(true, &request, nullptr);
}

bool RobotiqModbusLink::ReadStatus(RobotiqGripperStatus& out) noexcept {
  if (failed_) return false;
  if (ctx_ == nullptr) {
    std::snprintf(reason_.data(), reason_.size(), "gripper modbus %s: not connected", config_.device.c_str());
    return false;
  }
  return Transact(false, nullptr, &out);
}

}  // namespace slip::hw

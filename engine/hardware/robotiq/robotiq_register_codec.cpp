#include "engine/hardware/robotiq/robotiq_register_codec.h"

namespace slip::hw {
namespace {

std::uint8_t Bit(bool on, std::uint8_t mask) noexcept { return on ? mask : std::uint8_t{0}; }

}  // namespace

void PackRobotiqRequest(const RobotiqGripperRequest& request, std::uint8_t* bytes, std::uint8_t atr,
                        std::uint8_t ard) noexcept {
  bytes[0] = static_cast<std::uint8_t>(Bit(request.r_act != 0, kRobotiqActBit) | Bit(request.r_gto != 0, kRobotiqGtoBit) |
                                       Bit(atr != 0, kRobotiqAtrBit) | Bit(ard != 0, kRobotiqArdBit));
  bytes[1] = 0;
  bytes[2] = 0;
  bytes[3] = request.r_pr;
  bytes[4] = request.r_sp;
  bytes[5] = request.r_fr;
}

RobotiqGripperRequest UnpackRobotiqRequest(const std::uint8_t* bytes) noexcept {
  RobotiqGripperRequest r;
  r.r_act = (bytes[0] & kRobotiqActBit) ? 1 : 0;
  r.r_gto = (bytes[0] & kRobotiqGtoBit) ? 1 : 0;
  r.r_pr = bytes[3];
  r.r_sp = bytes[4];
  r.r_fr = bytes[5];
  return r;
}

void PackRobotiqStatus(const RobotiqGripperStatus& status, std::uint8_t* bytes, std::uint8_t current) noexcept {
  bytes[0] = static_cast<std::uint8_t>(Bit(status.g_act != 0, kRobotiqActBit) | Bit(status.g_gto != 0, kRobotiqGtoBit) |
                                       (status.g_sta & 0x03) << 4 | (status.g_obj & 0x03) << 6);
  bytes[1] = 0;
  bytes[2] = status.g_flt;
  bytes[3] = status.g_pr;
  bytes[4] = status.g_po;
  bytes[5] = current;
}

RobotiqGripperStatus UnpackRobotiqStatus(const std::uint8_t* bytes) noexcept {
  RobotiqGripperStatus s;
  s.g_act = (bytes[0] & kRobotiqActBit) ? 1 : 0;
  s.g_gto = (bytes[0] & kRobotiqGtoBit) ? 1 : 0;
  s.g_sta = static_cast<std::uint8_t>(bytes[0] >> 4 & 0x03);
  s.g_obj = static_cast<std::uint8_t>(bytes[0] >> 6 & 0x03);
  s.g_flt = bytes[2];
  s.g_pr = bytes[3];
  s.g_po = bytes[4];
  return s;
}

void RobotiqBytesToRegisters(const std::uint8_t* bytes, std::size_t count, std::uint16_t* registers) noexcept {
  for (std::size_t k = 0; k < count; ++k) {
    registers[k] = static_cast<std::uint16_t>(bytes[2 * k] << 8 | bytes[2 * k + 1]);
  }
}

void RobotiqRegistersToBytes(const std::uint16_t* registers, std::size_t count, std::uint8_t* bytes) noexcept {
  for (std::size_t k = 0; k < count; ++k) {
    bytes[2 * k] = static_cast<std::uint8_t>(registers[k] >> 8);
    bytes[2 * k + 1] = static_cast<std::uint8_t>(registers[k] & 0xFF);
  }
}

}  // namespace slip::hw

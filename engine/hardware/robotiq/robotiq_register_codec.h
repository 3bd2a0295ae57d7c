#pragma once
// The 2F-85's register bytes, both directions (Robotiq 2F-85 manual, "Control"): the request
// block (robot -> gripper, Modbus registers from 0x03E8) and the status block (gripper -> robot,
// from 0x07D0). Byte 2k is the high byte of register k of its block.
//   request  byte 0: rACT bit 0, rGTO bit 3, rATR bit 4, rARD bit 5; byte 3 rPR; 4 rSP; 5 rFR
//   status   byte 0: gACT bit 0, gGTO bit 3, gSTA bits 4-5, gOBJ bits 6-7; byte 2 gFLT;
//            byte 3 gPR; 4 gPO; 5 gCU [10 mA]
// Bytes 1 and 6..15 are reserved (0).

#include <cstddef>
#include <cstdint>

#include "engine/core/robotiq_registers.h"
#include "engine/hardware/hardware_links.h"

namespace slip::hw {

constexpr std::uint16_t kRobotiqRequestRegister = 0x03E8;  ///< first request register (1000)
constexpr std::uint16_t kRobotiqStatusRegister = 0x07D0;   ///< first status register (2000)
constexpr std::size_t kRobotiqRegisterBytes = 6;            ///< bytes that carry values, each block

// request byte 0
constexpr std::uint8_t kRobotiqActBit = 0x01;  ///< rACT / gACT
constexpr std::uint8_t kRobotiqGtoBit = 0x08;  ///< rGTO / gGTO
constexpr std::uint8_t kRobotiqAtrBit = 0x10;  ///< rATR: automatic release (emergency)
constexpr std::uint8_t kRobotiqArdBit = 0x20;  ///< rARD: auto-release direction

/// Writes the request's 6 bytes; rATR and rARD from `atr`, `ard` (0 or 1).
void PackRobotiqRequest(const RobotiqGripperRequest& request, std::uint8_t* bytes, std::uint8_t atr = 0,
                        std::uint8_t ard = 0) noexcept;
RobotiqGripperRequest UnpackRobotiqRequest(const std::uint8_t* bytes) noexcept;

/// Writes the status's 6 bytes; gCU from `current` [10 mA].
void PackRobotiqStatus(const RobotiqGripperStatus& status, std::uint8_t* bytes, std::uint8_t current = 0) noexcept;
/// gFLT takes the whole fault byte (any set bit is a fault).
RobotiqGripperStatus UnpackRobotiqStatus(const std::uint8_t* bytes) noexcept;

/// `count` registers from 2 * count bytes (high byte first), and back.
void RobotiqBytesToRegisters(const std::uint8_t* bytes, std::size_t count, std::uint16_t* registers) noexcept;
void RobotiqRegistersToBytes(const std::uint16_t* registers, std::size_t count, std::uint8_t* bytes) noexcept;

}  // namespace slip::hw

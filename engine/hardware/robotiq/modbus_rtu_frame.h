#pragma once
// The server side of Modbus RTU for the 2F-85's register blocks, pure bytes (no I/O): CRC-16, a
// re-framer for requests that takes each frame's length from its function code (a pseudo-terminal
// has no reliable 3.5-character silence), and the reply to one request.
//   FC03 / FC04 read holding / input registers: the status block (0x07D0) or the request block
//   (0x03E8), 1..8 registers inside one block; FC06 writes one and FC16 several request
//   registers; FC23 writes request registers, then reads; anything else: exception 01.
//   Exceptions: 01 illegal function, 02 illegal data address, 03 illegal data value.

#include <array>
#include <cstddef>
#include <cstdint>

#include "engine/hardware/robotiq/gripper_register_bank.h"

namespace slip::hw {

constexpr std::size_t kModbusMaxFrame = 256;

/// CRC-16/MODBUS: initial 0xFFFF, reflected polynomial 0xA001; sent low byte first.
std::uint16_t ModbusCrc16(const std::uint8_t* data, std::size_t size) noexcept;

enum class ModbusFrameEvent : std::uint8_t {
  kNeedMore,  ///< nothing complete yet
  kFrame,     ///< frame() holds a request whose CRC checks (any slave id)
  kDropped,   ///< a byte was dropped to resynchronise (bad CRC, impossible length)
};

class ModbusRequestFramer {
 public:
  /// Appends bytes (at most until a frame or a drop; returns how many it took) and reports.
  /// Call again with the rest while it returns something other than kNeedMore.
  ModbusFrameEvent Feed(const std::uint8_t* data, std::size_t size, std::size_t& consumed) noexcept;
  /// After a silence on the line: a buffered frame whose function code the framer does not know
  /// is taken whole when its CRC checks (kFrame), else dropped (kDropped); kNeedMore when empty.
  ModbusFrameEvent EndOfFrame() noexcept;
  const std::uint8_t* frame() const noexcept { return frame_.data(); }
  std::size_t frame_size() const noexcept { return frame_size_; }
  std::size_t pending() const noexcept { return size_; }

 private:
  ModbusFrameEvent Step() noexcept;
  ModbusFrameEvent Take(std::size_t size) noexcept;
  void Drop(std::size_t count) noexcept;
  void Append(std::uint8_t byte) noexcept;

  std::array<std::uint8_t, kModbusMaxFrame> buffer_{};
  std::size_t begin_ = 0;  // the buffered bytes are buffer_[begin_, begin_ + size_)
  std::size_t size_ = 0;
  std::array<std::uint8_t, kModbusMaxFrame> frame_{};
  std::size_t frame_size_ = 0;
};

/// Answers one request frame (CRC already checked) for slave `slave_id` over `bank`: writes the
/// reply into `reply` (kModbusMaxFrame bytes) and returns its size; 0 = no reply (another slave,
/// or broadcast id 0, whose writes are applied). `exception` gets the exception code sent (0 if none).
std::size_t AnswerModbusRequest(const std::uint8_t* frame, std::size_t size, int slave_id, GripperRegisterBank& bank,
                                std::uint8_t* reply, std::uint8_t& exception) noexcept;

}  // namespace slip::hw

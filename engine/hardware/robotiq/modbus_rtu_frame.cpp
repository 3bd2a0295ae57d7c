#include "engine/hardware/robotiq/modbus_rtu_frame.h"

#include <cstring>

#include "engine/hardware/robotiq/robotiq_register_codec.h"

namespace slip::hw {
namespace {

constexpr std::uint8_t kReadHolding = 0x03;
constexpr std::uint8_t kReadInput = 0x04;
constexpr std::uint8_t kWriteSingle = 0x06;
constexpr std::uint8_t kWriteMultiple = 0x10;
constexpr std::uint8_t kReadWriteMultiple = 0x17;
constexpr std::uint8_t kIllegalFunction = 0x01;
constexpr std::uint8_t kIllegalAddress = 0x02;
constexpr std::uint8_t kIllegalValue = 0x03;
constexpr std::size_t kBlockRegisters = kGripperBlockBytes / 2;

std::uint16_t Be16(const std::uint8_t* p) noexcept { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }

// The whole frame's size from its first bytes: 0 = need more, SIZE_MAX = unknown function.
constexpr std::size_t kUnknown = static_cast<std::size_t>(-1);
std::size_t FrameSize(const std::uint8_t* b, std::size_t have) noexcept {
  if (have < 2) return 0;
  switch (b[1]) {
    case kReadHolding:
    case kReadInput:
    case kWriteSingle: return 8;
    case kWriteMultiple: return have < 7 ? 0 : 9 + std::size_t{b[6]};
    case kReadWriteMultiple: return have < 11 ? 0 : 13 + std::size_t{b[10]};
    default: return kUnknown;
  }
}

std::size_t Finish(std::uint8_t* reply, std::size_t n) noexcept {
  const std::uint16_t crc = ModbusCrc16(reply, n);
  reply[n] = static_cast<std::uint8_t>(crc & 0xFF);
  reply[n + 1] = static_cast<std::uint8_t>(crc >> 8);
  return n + 2;
}

std::size_t Exception(std::uint8_t slave, std::uint8_t function, std::uint8_t code, std::uint8_t* reply,
                      std::uint8_t& exception) noexcept {
  exception = code;
  reply[0] = slave;
  reply[1] = static_cast<std::uint8_t>(function | 0x80);
  reply[2] = code;
  return Finish(reply, 3);
}

// Which block a register range lies in: 0 request, 1 status, -1 none. `offset` in registers.
int BlockOf(std::uint16_t start, std::size_t count, std::size_t& offset) noexcept {
  const auto in = [&](std::uint16_t base) {
    return start >= base && std::size_t{start} + count <= std::size_t{base} + kBlockRegisters;
  };
  if (in(kRobotiqRequestRegister)) {
    offset = start - kRobotiqRequestRegister;
    return 0;
  }
  if (in(kRobotiqStatusRegister)) {
    offset = start - kRobotiqStatusRegister;
    return 1;
  }
  return -1;
}

// Appends `count` registers from `start` (byte count first) to reply[n..]; 0 on a bad range.
std::size_t AppendRead(std::uint16_t start, std::size_t count, GripperRegisterBank& bank, std::uint8_t* reply,
                       std::size_t n, std::uint8_t& code) noexcept {
  if (count < 1 || count > 125) {
    code = kIllegalValue;
    return 0;
  }
  std::size_t offset = 0;
  const int block = BlockOf(start, count, offset);
  if (block < 0) {
    code = kIllegalAddress;
    return 0;
  }
  const GripperBlock bytes = block == 0 ? bank.RequestBytes() : bank.ReadStatusBytes();
  reply[n] = static_cast<std::uint8_t>(2 * count);
  std::memcpy(reply + n + 1, bytes.data() + 2 * offset, 2 * count);
  return n + 1 + 2 * count;
}

// Writes `count` registers (2 * count bytes at `data`) from `start`; false with `code` on a bad range.
bool ApplyWrite(std::uint16_t start, std::size_t count, const std::uint8_t* data, GripperRegisterBank& bank,
                std::uint8_t& code) noexcept {
  if (count < 1 || count > 123) {
    code = kIllegalValue;
    return false;
  }
  std::size_t offset = 0;
  if (BlockOf(start, count, offset) != 0) {
    code = kIllegalAddress;
    return false;
  }
  bank.WriteRequestBytes(2 * offset, data, 2 * count);
  return true;
}

}  // namespace

// CRC-16/MODBUS one byte at a time from a 256-entry table (the bitwise loop, precomputed).
struct Crc16Table {
  std::uint16_t v[256];
  constexpr Crc16Table() : v() {
    for (int i = 0; i < 256; ++i) {
      auto crc = static_cast<std::uint16_t>(i);
      for (int bit = 0; bit < 8; ++bit) {
        crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xA001) : static_cast<std::uint16_t>(crc >> 1);
      }
      v[i] = crc;
    }
  }
};
constexpr Crc16Table kCrc16Table;

std::uint16_t ModbusCrc16(const std::uint8_t* data, std::size_t size) noexcept {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint16_t>((crc >> 8) ^ kCrc16Table.v[(crc ^ data[i]) & 0xFF]);
  }
  return crc;
}

void ModbusRequestFramer::Drop(std::size_t count) noexcept {
  begin_ += count;
  size_ -= count;
  if (size_ == 0) begin_ = 0;
}

void ModbusRequestFramer::Append(std::uint8_t byte) noexcept {
  if (begin_ + size_ == buffer_.size()) {  // room at the front only: move the bytes there
    std::memmove(buffer_.data(), buffer_.data() + begin_, size_);
    begin_ = 0;
  }
  buffer_[begin_ + size_++] = byte;
}

ModbusFrameEvent ModbusRequestFramer::Take(std::size_t size) noexcept {
  std::memcpy(frame_.data(), buffer_.data() + begin_, size);
  frame_size_ = size;
  Drop(size);
  return ModbusFrameEvent::kFrame;
}

ModbusFrameEvent ModbusRequestFramer::Step() noexcept {
  const std::uint8_t* b = buffer_.data() + begin_;
  const std::size_t need = FrameSize(b, size_);
  if (need == 0 || need == kUnknown) return ModbusFrameEvent::kNeedMore;
  if (need > kModbusMaxFrame) {
    Drop(1);
    return ModbusFrameEvent::kDropped;
  }
  if (size_ < need) return ModbusFrameEvent::kNeedMore;
  const std::uint16_t crc = ModbusCrc16(b, need - 2);
  if (b[need - 2] != (crc & 0xFF) || b[need - 1] != (crc >> 8)) {
    Drop(1);
    return ModbusFrameEvent::kDropped;
  }
  return Take(need);
}

ModbusFrameEvent ModbusRequestFramer::Feed(const std::uint8_t* data, std::size_t size, std::size_t& consumed) noexcept {
  consumed = 0;
  // what is buffered may already hold a frame (after a drop)
  ModbusFrameEvent e = Step();
  if (e != ModbusFrameEvent::kNeedMore) return e;
  while (consumed < size) {
    if (size_ == buffer_.size()) {  // an unknown function filled the buffer: give up on it
      Drop(1);
      return ModbusFrameEvent::kDropped;
    }
    Append(data[consumed++]);
    e = Step();
    if (e != ModbusFrameEvent::kNeedMore) return e;
  }
  return ModbusFrameEvent::kNeedMore;
}

ModbusFrameEvent ModbusRequestFramer::EndOfFrame() noexcept {
  if (size_ == 0) return ModbusFrameEvent::kNeedMore;
  if (size_ >= 4) {
    const std::uint8_t* b = buffer_.data() + begin_;
    const std::uint16_t crc = ModbusCrc16(b, size_ - 2);
    if (b[size_ - 2] == (crc & 0xFF) && b[size_ - 1] == (crc >> 8)) return Take(size_);
  }
  Drop(1);
  return ModbusFrameEvent::kDropped;
}

std::size_t AnswerModbusRequest(const std::uint8_t* frame, std::size_t size, int slave_id, GripperRegisterBank& bank,
                                std::uint8_t* reply, std::uint8_t& exception) noexcept {
  exception = 0;
  if (size < 4) return 0;
  const std::uint8_t slave = frame[0];
  const bool broadcast = slave == 0;
  if (!broadcast && slave != slave_id) return 0;
  const std::uint8_t fn = frame[1];
  std::uint8_t code = 0;
  std::size_t n = 0;
  reply[0] = slave;
  reply[1] = fn;
  switch (fn) {
    case kReadHolding:
    case kReadInput:
      if (size != 8) break;
      n = AppendRead(Be16(frame + 2), Be16(frame + 4), bank, reply, 2, code);
      break;
    case kWriteSingle:
      if (size != 8) break;
      if (ApplyWrite(Be16(frame + 2), 1, frame + 4, bank, code)) {
        std::memcpy(reply + 2, frame + 2, 4);
        n = 6;
      }
      break;
    case kWriteMultiple: {
      if (size < 9) break;
      const std::size_t count = Be16(frame + 4);
      if (frame[6] != 2 * count || size != 9 + std::size_t{frame[6]}) {
        code = kIllegalValue;
        break;
      }
      if (ApplyWrite(Be16(frame + 2), count, frame + 7, bank, code)) {
        std::memcpy(reply + 2, frame + 2, 4);
        n = 6;
      }
      break;
    }
    case kReadWriteMultiple: {
      if (size < 13) break;
      const std::size_t write_count = Be16(frame + 8);
      if (frame[10] != 2 * write_count || size != 13 + std::size_t{frame[10]}) {
        code = kIllegalValue;
        break;
      }
      if (ApplyWrite(Be16(frame + 6), write_count, frame + 11, bank, code)) {
        n = AppendRead(Be16(frame + 2), Be16(frame + 4), bank, reply, 2, code);
      }
      break;
    }
    default:
      code = kIllegalFunction;
      break;
  }
  if (broadcast) return 0;
  if (n == 0) return Exception(slave, fn, code == 0 ? kIllegalValue : code, reply, exception);
  return Finish(reply, n);
}

}  // namespace slip::hw

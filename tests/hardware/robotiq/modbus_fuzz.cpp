// libFuzzer target: the gripper's Modbus RTU server side (re-framer and request answers) on any
// bytes. The first byte picks the chunk size the rest arrives in. Aborts when a reply breaks the
// protocol (over-long, bad CRC, wrong slave, unexpected function byte).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/robotiq/modbus_rtu_frame.h"
#include "engine/hardware/robotiq/robotiq_register_codec.h"

namespace {

void Check(bool ok) {
  if (!ok) std::abort();
}

void AnswerAndCheck(const slip::hw::ModbusRequestFramer& framer, slip::hw::GripperRegisterBank& bank) {
  using namespace slip::hw;
  const std::uint8_t* f = framer.frame();
  const std::size_t n = framer.frame_size();
  Check(n >= 4 && n <= kModbusMaxFrame);
  const std::uint16_t crc = ModbusCrc16(f, n - 2);
  Check(f[n - 2] == (crc & 0xFF) && f[n - 1] == (crc >> 8));
  std::uint8_t reply[kModbusMaxFrame];
  std::uint8_t exception = 0xFF;
  const std::size_t r = AnswerModbusRequest(f, n, 9, bank, reply, exception);
  if (f[0] != 9) {
    Check(r == 0);
    return;
  }
  Check(r >= 5 && r <= kModbusMaxFrame);
  Check(reply[0] == 9);
  const std::uint16_t rcrc = ModbusCrc16(reply, r - 2);
  Check(reply[r - 2] == (rcrc & 0xFF) && reply[r - 1] == (rcrc >> 8));
  if (exception != 0) {
    Check(r == 5 && reply[1] == (f[1] | 0x80) && reply[2] == exception);
  } else {
    Check(reply[1] == f[1]);
  }
  const GripperBlock status = bank.ReadStatusBytes();
  (void)UnpackRobotiqStatus(status.data());
  (void)UnpackRobotiqRequest(bank.RequestBytes().data());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slip::hw;
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 32;
  ++data;
  --size;
  GripperRegisterBank bank;
  ModbusRequestFramer framer;
  for (std::size_t i = 0; i < size; i += chunk) {
    const std::size_t n = size - i < chunk ? size - i : chunk;
    std::size_t offset = 0;
    for (;;) {
      std::size_t used = 0;
      const ModbusFrameEvent e = framer.Feed(data + i + offset, n - offset, used);
      offset += used;
      Check(offset <= n);
      if (e == ModbusFrameEvent::kNeedMore) break;
      if (e == ModbusFrameEvent::kFrame) AnswerAndCheck(framer, bank);
    }
    Check(offset == n);
  }
  // the line falls silent: whatever is buffered is taken or dropped
  for (int guard = 0; guard <= static_cast<int>(kModbusMaxFrame) * 2; ++guard) {
    ModbusFrameEvent e = framer.EndOfFrame();
    if (e == ModbusFrameEvent::kNeedMore) break;
    if (e == ModbusFrameEvent::kFrame) AnswerAndCheck(framer, bank);
    std::size_t used = 0;
    while ((e = framer.Feed(nullptr, 0, used)) != ModbusFrameEvent::kNeedMore) {
      if (e == ModbusFrameEvent::kFrame) AnswerAndCheck(framer, bank);
    }
  }
  Check(framer.pending() == 0);
  return 0;
}

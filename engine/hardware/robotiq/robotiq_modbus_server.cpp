#include "engine/hardware/robotiq/robotiq_modbus_server.h"

#include "engine/hardware/robotiq/modbus_rtu_frame.h"

namespace slip::hw {
namespace {

constexpr double kIdlePollS = 0.02;
// silence that ends a frame of unknown length: t3.5 is 1.75 ms above 19200 baud; a pty's
// writes arrive whole, so a few milliseconds are plenty
constexpr double kSilenceS = 0.004;
constexpr double kWriteTimeoutS = 0.1;

}  // namespace

RobotiqModbusServer::RobotiqModbusServer(GripperRegisterBank& bank, RobotiqModbusServerConfig config)
    : bank_(bank), config_(config) {
  thread_ = std::thread([this] { Serve(); });
}

RobotiqModbusServer::~RobotiqModbusServer() { Stop(); }

void RobotiqModbusServer::Stop() noexcept {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  pty_.Close();
}

ModbusServerCounters RobotiqModbusServer::counters() const noexcept {
  return {requests_.load(), exceptions_.load(), bad_frames_.load(), other_slave_.load()};
}

void RobotiqModbusServer::Serve() noexcept {
  ModbusRequestFramer framer;
  std::uint8_t reply[kModbusMaxFrame];
  auto handle = [&](ModbusFrameEvent e) {
    if (e == ModbusFrameEvent::kDropped) {
      ++bad_frames_;
      return;
    }
    std::uint8_t exception = 0;
    const std::size_t n =
        AnswerModbusRequest(framer.frame(), framer.frame_size(), config_.slave_id, bank_, reply, exception);
    if (framer.frame()[0] != config_.slave_id) {
      if (framer.frame()[0] != 0) ++other_slave_;
      return;
    }
    ++requests_;
    if (exception != 0) ++exceptions_;
    if (n > 0) (void)pty_.Write(reply, n, kWriteTimeoutS);
  };
  auto drain = [&](const std::uint8_t* data, std::size_t size) {
    std::size_t offset = 0;
    for (;;) {
      std::size_t used = 0;
      const ModbusFrameEvent e = framer.Feed(data + offset, size - offset, used);
      offset += used;
      if (e == ModbusFrameEvent::kNeedMore) return;
      handle(e);
    }
  };
  std::uint8_t buf[512];
  while (!stop_.load()) {
    const long n = pty_.Read(buf, sizeof(buf), framer.pending() > 0 ? kSilenceS : kIdlePollS);
    if (n < 0) return;
    if (n > 0) {
      drain(buf, static_cast<std::size_t>(n));
      continue;
    }
    for (ModbusFrameEvent e = framer.EndOfFrame(); e != ModbusFrameEvent::kNeedMore; e = framer.EndOfFrame()) {
      handle(e);
      drain(buf, 0);
    }
  }
}

}  // namespace slip::hw

// FingertipStreamServer over its pseudo-terminal, driven by hand-made packets.
#include "engine/hardware/fingertips/fingertip_stream_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include "engine/hardware/fingertips/fingertip_protocol.h"
#include "engine/hardware/serial/serial_port.h"

namespace slip::hw {
namespace {

bool WaitUntil(const std::function<bool()>& done, double timeout_s = 2.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return done();
}

TactileFrame Frame(std::uint16_t base, std::int16_t d0, std::int16_t d1) {
  TactileFrame f;
  for (int i = 0; i < kFrameTaxels; ++i) f.s[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(base + i);
  f.d = {d0, d1};
  return f;
}

TEST(FingertipStreamServerTest, AnswersReadSensorsAndCountsBadPackets) {
  FingertipStreamServer server;
  server.Publish(Frame(50, -1, 1));
  SerialPort port;
  port.Open(server.device_path());
  std::uint8_t out[kFingertipMaxPacket];
  const std::size_t n = EncodeFingertipPacket(0x61, nullptr, 0, out);
  ASSERT_TRUE(port.Write(out, n, 1.0));
  std::vector<FingertipPacket> packets;
  FingertipReframer reframer(true);
  std::uint8_t buf[256];
  ASSERT_TRUE(WaitUntil([&] {
    const long r = port.Read(buf, sizeof(buf), 0.01);
    if (r > 0) {
      reframer.Feed(buf, static_cast<std::size_t>(r), [&](const FingertipPacket& p) { packets.push_back(p); },
                    [](FingertipFrameEvent) {});
    }
    return packets.size() == 3;
  }));
  EXPECT_EQ(packets[0].command, 0x61);
  FingertipSetAssembler a;
  bool done = false;
  for (const auto& p : packets) {
    FingertipRecords rec;
    ASSERT_EQ(ParseFingertipRecords(p, rec), FingertipRecordError::kNone);
    done = a.Apply(rec);
  }
  EXPECT_TRUE(done);
  EXPECT_EQ(a.frame().s, Frame(50, -1, 1).s);
  EXPECT_FALSE(server.streaming());  // READ_SENSORS does not start the stream

  const std::uint8_t overlong[] = {0x9A, 0x00, 0x58, 0xFF};
  ASSERT_TRUE(port.Write(overlong, sizeof(overlong), 1.0));
  const std::uint8_t boot[] = {0x9A, 0x00, 0xE2, 0x00};
  ASSERT_TRUE(port.Write(boot, sizeof(boot), 1.0));
  EXPECT_TRUE(WaitUntil([&] { return server.counters().bad_packets == 2; }));
  EXPECT_EQ(server.counters().commands, 1u);
}

TEST(FingertipStreamServerTest, NobodyReadingDropsSetsInsteadOfBlocking) {
  FingertipStreamServer server;
  SerialPort port;
  port.Open(server.device_path());
  std::uint8_t out[kFingertipMaxPacket];
  const std::uint8_t period = 1;
  ASSERT_TRUE(port.Write(out, EncodeFingertipPacket(0x58, &period, 1, out), 1.0));
  ASSERT_TRUE(WaitUntil([&] { return server.streaming(); }));
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) server.Publish(Frame(1, 0, 0));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  const FingertipServerCounters c = server.counters();
  EXPECT_EQ(c.frames_sent + c.frames_dropped, 200u);
  EXPECT_EQ(c.sets_sent, 10 * c.frames_sent);  // 10 ms frames at 1 ms
  EXPECT_GT(c.frames_dropped, 0u);
}

}  // namespace
}  // namespace slip::hw

// FingertipLink against FingertipStreamServer over a pseudo-terminal.
#include "engine/hardware/fingertips/fingertip_link.h"

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "engine/hardware/fingertips/fingertip_protocol.h"
#include "engine/hardware/fingertips/fingertip_stream_server.h"
#include "engine/hardware/serial/pseudo_terminal.h"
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

FingertipLinkConfig Config(const std::string& device) {
  FingertipLinkConfig c;
  c.device = device;
  c.check_crc = true;
  c.version_timeout_s = 1.0;
  return c;
}

std::string ConnectError(FingertipLink& link) {
  try {
    link.Connect();
  } catch (const HardwareError& e) {
    return e.what();
  }
  return "";
}

TEST(FingertipLinkTest, StreamsFramesWithHostTimeAndStopsOnDisconnect) {
  FingertipStreamServer server;
  FingertipLink link(Config(server.device_path()));
  link.Connect();
  EXPECT_EQ(link.firmware_version(), "slipsim-tsf85 1.0.6");
  ASSERT_TRUE(WaitUntil([&] { return server.streaming(); }));
  EXPECT_EQ(server.autosend_period_ms(), 1);

  TactileFrame frame;
  bool fresh = true;
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_FALSE(fresh);  // nothing published yet

  const TactileFrame sent = Frame(2000, 300, -40);
  server.Publish(sent);
  ASSERT_TRUE(WaitUntil([&] { return link.counters().data_sets == 1; }));
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_TRUE(fresh);
  EXPECT_EQ(frame.s, sent.s);
  EXPECT_EQ(frame.d, sent.d);
  EXPECT_LE(frame.time, now);
  EXPECT_GT(frame.time, now - 1.0);
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_FALSE(fresh);  // a stalled stream: the caller counts these
  EXPECT_EQ(frame.s, sent.s);
  EXPECT_EQ(link.counters().bad_packets, 0u);
  EXPECT_EQ(link.counters().packets, 3u);

  link.Disconnect();
  EXPECT_TRUE(WaitUntil([&] { return !server.streaming(); }));
  EXPECT_FALSE(link.Latest(frame, fresh));
  EXPECT_NE(std::string(link.failure_reason()).find("not connected"), std::string::npos);
}

TEST(FingertipLinkTest, DynamicIsThePeakSinceThePreviousLatest) {
  FingertipStreamServer server;
  FingertipLink link(Config(server.device_path()));
  link.Connect();
  ASSERT_TRUE(WaitUntil([&] { return server.streaming(); }));
  server.Publish(Frame(100, 10, 1));
  server.Publish(Frame(100, -50, 3));
  server.Publish(Frame(100, 20, -2));
  ASSERT_TRUE(WaitUntil([&] { return link.counters().data_sets == 3; }));
  TactileFrame frame;
  bool fresh = false;
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_TRUE(fresh);
  EXPECT_EQ(frame.d[0], -50);
  EXPECT_EQ(frame.d[1], 3);
  server.Publish(Frame(100, 4, 5));
  ASSERT_TRUE(WaitUntil([&] { return link.counters().data_sets == 4; }));
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_EQ(frame.d[0], 4);
  EXPECT_EQ(frame.d[1], 5);
}

TEST(FingertipLinkTest, DeviceGoneIsFalseWithOneLineReason) {
  FingertipStreamServer server;
  FingertipLink link(Config(server.device_path()));
  link.Connect();
  server.Publish(Frame(1, 0, 0));
  server.Stop();
  TactileFrame frame;
  bool fresh = false;
  ASSERT_TRUE(WaitUntil([&] { return !link.Latest(frame, fresh); }));
  const std::string reason = link.failure_reason();
  EXPECT_EQ(reason.rfind("tactile " + server.device_path() + ": device gone", 0), 0u) << reason;
  EXPECT_EQ(reason.find('\n'), std::string::npos);
  EXPECT_FALSE(link.Latest(frame, fresh));  // stays failed
  link.Disconnect();
}

TEST(FingertipLinkTest, MissingDeviceAndSilentDeviceFailToConnect) {
  FingertipLink missing(Config("/dev/no-such-fingertips"));
  EXPECT_EQ(ConnectError(missing), "tactile: serial /dev/no-such-fingertips: open: No such file or directory");
  PseudoTerminal silent;
  FingertipLinkConfig c = Config(silent.slave_path());
  c.version_timeout_s = 0.1;
  FingertipLink link(c);
  EXPECT_EQ(ConnectError(link), "tactile " + silent.slave_path() +
                                    ": no reply to GET_VERSION within 0.1 s (not the fingertips' hub, or it is not powered)");
  FingertipLinkConfig bad = Config(silent.slave_path());
  bad.autosend_period_ms = 0;
  FingertipLink zero(bad);
  EXPECT_NE(ConnectError(zero).find("autosend period 0 ms outside 1..255"), std::string::npos);
}

TEST(FingertipLinkTest, BadPacketsFromTheDeviceAreCountedNotFatal) {
  // a hand-played device: version reply, then a bad crc, an unknown record, and a good set
  PseudoTerminal dev;
  std::thread device([&] {
    std::uint8_t buf[256];
    std::uint8_t out[kFingertipMaxPacket];
    long got = 0;
    for (int i = 0; i < 200 && got < 9; ++i) {  // AUTOSEND 0 (5 bytes) + GET_VERSION (4 bytes)
      const long n = dev.Read(buf, sizeof(buf), 0.01);
      if (n > 0) got += n;
    }
    const char v[] = "1.0.6";
    std::size_t n = EncodeFingertipPacket(0xE3, reinterpret_cast<const std::uint8_t*>(v), 5, out);
    (void)dev.Write(out, n, 1.0);
    const std::uint8_t dyn[] = {0x20, 0x00, 0x01};
    n = EncodeFingertipPacket(0x58, dyn, 3, out);
    out[1] ^= 0x01;
    (void)dev.Write(out, n, 1.0);
    const std::uint8_t unknown[] = {0x90, 0x00};
    n = EncodeFingertipPacket(0x58, unknown, 2, out);
    (void)dev.Write(out, n, 1.0);
    std::uint8_t set[kFingertipSetBytes];
    (void)dev.Write(set, EncodeFingertipDataSet(Frame(5, 6, 7), 0x58, set), 1.0);
  });
  FingertipLink link(Config(dev.slave_path()));
  link.Connect();
  device.join();
  ASSERT_TRUE(WaitUntil([&] { return link.counters().data_sets == 1; }));
  EXPECT_EQ(link.firmware_version(), "1.0.6");
  EXPECT_EQ(link.counters().bad_packets, 2u);
  TactileFrame frame;
  bool fresh = false;
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_TRUE(fresh);
  EXPECT_EQ(frame.d[1], 7);
}

}  // namespace
}  // namespace slip::hw

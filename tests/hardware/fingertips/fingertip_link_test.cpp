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
  ASSERT_TRUE(WaitUntil([&] { return link.counters().frames == 1; }));
  EXPECT_EQ(link.sets_per_frame(), 10);  // 100 Hz frames of 1 ms sets
  EXPECT_EQ(link.counters().data_sets, 10u);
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
  EXPECT_EQ(link.counters().packets, 12u);  // the statics, then a dynamic packet per set

  link.Disconnect();
  EXPECT_TRUE(WaitUntil([&] { return !server.streaming(); }));
  EXPECT_FALSE(link.Latest(frame, fresh));
  EXPECT_NE(std::string(link.failure_reason()).find("not connected"), std::string::npos);
}

TEST(FingertipLinkTest, EveryFrameOnceInOrderWithItsOwnPeakAndTime) {
  // three frames before the caller reads (a 125 Hz caller, 100 Hz frames, a late read): each comes
  // out once, oldest first, with its own dynamic values, not merged
  FingertipStreamServer server;
  FingertipLink link(Config(server.device_path()));
  link.Connect();
  ASSERT_TRUE(WaitUntil([&] { return server.streaming(); }));
  server.Publish(Frame(100, 10, 1));
  server.Publish(Frame(200, -50, 3));
  server.Publish(Frame(300, 20, -2));
  ASSERT_TRUE(WaitUntil([&] { return link.counters().frames == 3; }));
  TactileFrame frame;
  bool fresh = false;
  double previous = 0.0;
  for (const TactileFrame& want : {Frame(100, 10, 1), Frame(200, -50, 3), Frame(300, 20, -2)}) {
    ASSERT_TRUE(link.Latest(frame, fresh));
    EXPECT_TRUE(fresh);
    EXPECT_EQ(frame.s, want.s);
    EXPECT_EQ(frame.d, want.d);
    EXPECT_GT(frame.time, previous);
    previous = frame.time;
  }
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_FALSE(fresh);
  EXPECT_EQ(frame.d, Frame(300, 20, -2).d);  // the latest frame handed out stays
  server.Publish(Frame(400, 4, 5));
  ASSERT_TRUE(WaitUntil([&] { return link.counters().frames == 4; }));
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_TRUE(fresh);
  EXPECT_EQ(frame.d[0], 4);
  EXPECT_EQ(frame.d[1], 5);
  EXPECT_EQ(link.counters().frames_dropped, 0u);
}

TEST(FingertipLinkTest, AFrameIsThePeakOfItsDataSets) {
  // a hand-played sensor at 1 kHz: 5 sets per 200 Hz frame, the largest magnitude wins, sign kept
  PseudoTerminal dev;
  std::thread device([&] {
    std::uint8_t buf[256];
    std::uint8_t out[kFingertipSetBytes];
    long got = 0;
    for (int i = 0; i < 200 && got < 9; ++i) {  // AUTOSEND 0 + GET_VERSION
      const long n = dev.Read(buf, sizeof(buf), 0.01);
      if (n > 0) got += n;
    }
    const char v[] = "1.0.6";
    (void)dev.Write(out, EncodeFingertipPacket(0xE3, reinterpret_cast<const std::uint8_t*>(v), 5, out), 1.0);
    const std::int16_t d0[] = {3, -9, 8, 0, 1, /* frame 2 */ 0, 0, 0, 0, 0, /* frame 3, incomplete */ 700};
    const std::int16_t d1[] = {-1, 2, 7, -7, 6, /* frame 2 */ 0, 0, -1, 0, 0, /* frame 3 */ 700};
    for (std::size_t k = 0; k < sizeof(d0) / sizeof(d0[0]); ++k) {
      TactileFrame f = Frame(static_cast<std::uint16_t>(10 * k), d0[k], d1[k]);
      (void)dev.Write(out, EncodeFingertipDataSet(f, 0x58, out), 1.0);
    }
  });
  FingertipLinkConfig c = Config(dev.slave_path());
  c.frame_rate_hz = 200.0;
  FingertipLink link(c);
  link.Connect();
  device.join();
  ASSERT_TRUE(WaitUntil([&] { return link.counters().data_sets == 11; }));
  EXPECT_EQ(link.counters().frames, 2u);
  TactileFrame frame;
  bool fresh = false;
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_TRUE(fresh);
  EXPECT_EQ(frame.d[0], -9);
  EXPECT_EQ(frame.d[1], 7);  // the first of equal magnitudes
  EXPECT_EQ(frame.s, Frame(40, 0, 0).s);  // the statics of the frame's last set
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_TRUE(fresh);
  EXPECT_EQ(frame.d[0], 0);
  EXPECT_EQ(frame.d[1], -1);
  ASSERT_TRUE(link.Latest(frame, fresh));
  EXPECT_FALSE(fresh);  // the third frame has one set of five
  link.Disconnect();
}

TEST(FingertipLinkTest, ASlowCallerLosesTheOldestFramesNotTheLatest) {
  FingertipStreamServer server;
  FingertipLinkConfig c = Config(server.device_path());
  c.max_queued_frames = 2;
  FingertipLink link(c);
  link.Connect();
  ASSERT_TRUE(WaitUntil([&] { return server.streaming(); }));
  for (int i = 1; i <= 5; ++i) server.Publish(Frame(100, static_cast<std::int16_t>(i), 0));
  ASSERT_TRUE(WaitUntil([&] { return link.counters().frames == 5; }));
  EXPECT_EQ(link.counters().frames_dropped, 3u);
  TactileFrame frame;
  bool fresh = false;
  for (int want : {4, 5}) {
    ASSERT_TRUE(link.Latest(frame, fresh));
    EXPECT_TRUE(fresh);
    EXPECT_EQ(frame.d[0], want);
  }
}

TEST(FingertipLinkTest, AFrameRateThatIsNotWholeSetsFailsToConnect) {
  FingertipStreamServer server;
  FingertipLinkConfig c = Config(server.device_path());
  c.frame_rate_hz = 300.0;  // 3.33 sets of 1 ms
  FingertipLink link(c);
  EXPECT_EQ(ConnectError(link), "tactile " + server.device_path() +
                                    ": frame rate 300 Hz is not a whole number of 1 ms AUTOSEND periods");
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
  FingertipLinkConfig c = Config(dev.slave_path());
  c.frame_rate_hz = 1000.0;  // one set per frame
  FingertipLink link(c);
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

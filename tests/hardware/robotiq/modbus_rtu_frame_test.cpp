#include "engine/hardware/robotiq/modbus_rtu_frame.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/hardware/robotiq/robotiq_register_codec.h"

namespace slip::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

const Bytes kClose = {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x09, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0x42, 0x29};
const Bytes kOpen = {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x09, 0x00, 0x00, 0x00, 0xFF, 0xFF, 0x72, 0x19};
const Bytes kReset = {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x73, 0x30};
const Bytes kWriteReply = {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x01, 0x30};
const Bytes kReadFc03 = {0x09, 0x03, 0x07, 0xD0, 0x00, 0x03, 0x04, 0x0E};
const Bytes kReadFc04 = {0x09, 0x04, 0x07, 0xD0, 0x00, 0x03, 0xB1, 0xCE};
const Bytes kGraspedReply = {0x09, 0x04, 0x06, 0xB9, 0x00, 0x00, 0xFF, 0xBD, 0x00, 0x5C, 0x9A};

Bytes WithCrc(Bytes b) {
  const std::uint16_t crc = ModbusCrc16(b.data(), b.size());
  b.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  b.push_back(static_cast<std::uint8_t>(crc >> 8));
  return b;
}

// Feeds `bytes` in chunks of `chunk`; the frames it yields and the drops it counted.
std::vector<Bytes> Frames(ModbusRequestFramer& f, const Bytes& bytes, std::size_t chunk, int* dropped = nullptr) {
  std::vector<Bytes> out;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    const std::size_t n = std::min(chunk, bytes.size() - i);
    std::size_t off = 0;
    for (;;) {
      std::size_t used = 0;
      const ModbusFrameEvent e = f.Feed(bytes.data() + i + off, n - off, used);
      off += used;
      if (e == ModbusFrameEvent::kNeedMore) break;
      if (e == ModbusFrameEvent::kFrame) out.emplace_back(f.frame(), f.frame() + f.frame_size());
      if (e == ModbusFrameEvent::kDropped && dropped != nullptr) ++*dropped;
    }
  }
  return out;
}

// As the server does after a silence on the line: take or drop what is buffered, re-framing the rest.
std::vector<Bytes> FramesAfterSilence(ModbusRequestFramer& f, int* dropped) {
  std::vector<Bytes> out;
  for (ModbusFrameEvent e = f.EndOfFrame(); e != ModbusFrameEvent::kNeedMore; e = f.EndOfFrame()) {
    if (e == ModbusFrameEvent::kFrame) out.emplace_back(f.frame(), f.frame() + f.frame_size());
    if (e == ModbusFrameEvent::kDropped) ++*dropped;
    std::size_t used = 0;
    for (ModbusFrameEvent r = f.Feed(nullptr, 0, used); r != ModbusFrameEvent::kNeedMore; r = f.Feed(nullptr, 0, used)) {
      if (r == ModbusFrameEvent::kFrame) out.emplace_back(f.frame(), f.frame() + f.frame_size());
      if (r == ModbusFrameEvent::kDropped) ++*dropped;
    }
  }
  return out;
}

Bytes Answer(const Bytes& frame, GripperRegisterBank& bank, std::uint8_t* exception = nullptr) {
  std::uint8_t reply[kModbusMaxFrame];
  std::uint8_t ex = 0;
  const std::size_t n = AnswerModbusRequest(frame.data(), frame.size(), 9, bank, reply, ex);
  if (exception != nullptr) *exception = ex;
  return Bytes(reply, reply + n);
}

TEST(ModbusRtuFrameTest, CrcOfTheManualsFrames) {
  for (const Bytes& f : {kClose, kOpen, kReset, kWriteReply, kReadFc03, kReadFc04, kGraspedReply}) {
    EXPECT_EQ(WithCrc(Bytes(f.begin(), f.end() - 2)), f);
  }
}

TEST(ModbusRtuFrameTest, FramesOverAnyChunkingAndTwoInOneRead) {
  Bytes stream = kClose;
  stream.insert(stream.end(), kReadFc04.begin(), kReadFc04.end());
  for (std::size_t chunk : {std::size_t{1}, std::size_t{2}, std::size_t{5}, stream.size()}) {
    ModbusRequestFramer f;
    const std::vector<Bytes> frames = Frames(f, stream, chunk);
    ASSERT_EQ(frames.size(), 2u) << "chunk " << chunk;
    EXPECT_EQ(frames[0], kClose);
    EXPECT_EQ(frames[1], kReadFc04);
    EXPECT_EQ(f.pending(), 0u);
  }
}

TEST(ModbusRtuFrameTest, BadCrcDropsBytesUntilTheNextFrame) {
  Bytes bad = kClose;
  bad[13] ^= 0x01;
  Bytes stream = bad;
  stream.insert(stream.end(), kReadFc03.begin(), kReadFc03.end());
  ModbusRequestFramer f;
  int dropped = 0;
  std::vector<Bytes> frames = Frames(f, stream, stream.size(), &dropped);
  const std::vector<Bytes> late = FramesAfterSilence(f, &dropped);
  frames.insert(frames.end(), late.begin(), late.end());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0], kReadFc03);
  EXPECT_GT(dropped, 0);
}

TEST(ModbusRtuFrameTest, ShortFrameWaitsThenSilenceDropsIt) {
  ModbusRequestFramer f;
  EXPECT_TRUE(Frames(f, Bytes(kReadFc04.begin(), kReadFc04.end() - 1), 64).empty());
  EXPECT_EQ(f.pending(), 7u);
  int drops = 0;
  while (f.EndOfFrame() == ModbusFrameEvent::kDropped) ++drops;
  EXPECT_EQ(f.pending(), 0u);
  EXPECT_EQ(drops, 7);
}

TEST(ModbusRtuFrameTest, UnknownFunctionFramedBySilenceGetsIllegalFunction) {
  const Bytes fc2b = WithCrc({0x09, 0x2B, 0x0E, 0x01, 0x00});  // read device identification
  ModbusRequestFramer f;
  EXPECT_TRUE(Frames(f, fc2b, 64).empty());
  ASSERT_EQ(f.EndOfFrame(), ModbusFrameEvent::kFrame);
  GripperRegisterBank bank;
  std::uint8_t ex = 0;
  const Bytes reply = Answer(Bytes(f.frame(), f.frame() + f.frame_size()), bank, &ex);
  EXPECT_EQ(reply, WithCrc({0x09, 0xAB, 0x01}));
  EXPECT_EQ(ex, 0x01);
}

TEST(ModbusRtuFrameTest, WriteThenReadTheManualsExchange) {
  GripperRegisterBank bank;
  EXPECT_EQ(Answer(kClose, bank), kWriteReply);
  EXPECT_EQ(bank.request_writes(), 1u);
  const RobotiqGripperRequest r = bank.Request();
  EXPECT_EQ(r.r_act, 1);
  EXPECT_EQ(r.r_gto, 1);
  EXPECT_EQ(r.r_pr, 255);
  RobotiqGripperStatus s;
  s.g_gto = 1;
  s.g_obj = 2;
  s.g_pr = 0xFF;
  s.g_po = 0xBD;
  bank.SetStatus(s);
  EXPECT_EQ(Answer(kReadFc04, bank), kGraspedReply);
  // FC03 reads the same block (the 2016 manual's function)
  const Bytes fc03 = Answer(kReadFc03, bank);
  ASSERT_EQ(fc03.size(), kGraspedReply.size());
  EXPECT_EQ(fc03[1], 0x03);
  EXPECT_EQ(Bytes(fc03.begin() + 2, fc03.end() - 2), Bytes(kGraspedReply.begin() + 2, kGraspedReply.end() - 2));
  EXPECT_EQ(bank.status_reads(), 2u);
}

TEST(ModbusRtuFrameTest, ReadOfTheRequestBlockAndSingleWrite) {
  GripperRegisterBank bank;
  EXPECT_EQ(Answer(WithCrc({0x09, 0x06, 0x03, 0xE9, 0x00, 0x80}), bank), WithCrc({0x09, 0x06, 0x03, 0xE9, 0x00, 0x80}));
  EXPECT_EQ(bank.Request().r_pr, 0x80);
  EXPECT_EQ(Answer(WithCrc({0x09, 0x03, 0x03, 0xE8, 0x00, 0x02}), bank), WithCrc({0x09, 0x03, 0x04, 0x00, 0x00, 0x00, 0x80}));
}

TEST(ModbusRtuFrameTest, ReadWriteMultipleWritesThenReads) {
  GripperRegisterBank bank;
  RobotiqGripperStatus s;
  s.g_po = 0x42;
  bank.SetStatus(s);
  const Bytes fc23 = WithCrc({0x09, 0x17, 0x07, 0xD0, 0x00, 0x03, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x09, 0x00, 0x00, 0x10, 0x20, 0x30});
  const Bytes reply = Answer(fc23, bank);
  ASSERT_EQ(reply.size(), 11u);
  EXPECT_EQ(reply[1], 0x17);
  EXPECT_EQ(reply[2], 6);
  EXPECT_EQ(reply[7], 0x42);
  EXPECT_EQ(bank.Request().r_pr, 0x10);
  EXPECT_EQ(bank.Request().r_fr, 0x30);
}

TEST(ModbusRtuFrameTest, ExceptionsForBadAddressCountAndOtherSlaves) {
  GripperRegisterBank bank;
  std::uint8_t ex = 0;
  // status block is read-only
  EXPECT_EQ(Answer(WithCrc({0x09, 0x10, 0x07, 0xD0, 0x00, 0x01, 0x02, 0x00, 0x00}), bank, &ex), WithCrc({0x09, 0x90, 0x02}));
  EXPECT_EQ(ex, 0x02);
  // past the block's 8 registers
  EXPECT_EQ(Answer(WithCrc({0x09, 0x04, 0x07, 0xD0, 0x00, 0x09}), bank), WithCrc({0x09, 0x84, 0x02}));
  // zero registers
  EXPECT_EQ(Answer(WithCrc({0x09, 0x04, 0x07, 0xD0, 0x00, 0x00}), bank), WithCrc({0x09, 0x84, 0x03}));
  // byte count disagreeing with the register count
  EXPECT_EQ(Answer(WithCrc({0x09, 0x10, 0x03, 0xE8, 0x00, 0x02, 0x02, 0x00, 0x00}), bank), WithCrc({0x09, 0x90, 0x03}));
  // another slave: no reply, nothing written
  Bytes other = kClose;
  other[0] = 0x0A;
  EXPECT_TRUE(Answer(WithCrc(Bytes(other.begin(), other.end() - 2)), bank).empty());
  EXPECT_EQ(bank.request_writes(), 0u);
  // broadcast: written, no reply
  Bytes broadcast(kClose.begin(), kClose.end() - 2);
  broadcast[0] = 0;
  EXPECT_TRUE(Answer(WithCrc(broadcast), bank).empty());
  EXPECT_EQ(bank.request_writes(), 1u);
}

}  // namespace
}  // namespace slip::hw

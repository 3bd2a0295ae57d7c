#include "engine/hardware/fingertips/fingertip_protocol.h"

#include <gtest/gtest.h>

#include <vector>

namespace slip::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Collected {
  std::vector<FingertipPacket> packets;
  std::vector<FingertipFrameEvent> errors;
};

Collected FeedChunks(FingertipReframer& r, const Bytes& bytes, std::size_t chunk) {
  Collected c;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    const std::size_t n = std::min(chunk, bytes.size() - i);
    r.Feed(bytes.data() + i, n, [&](const FingertipPacket& p) { c.packets.push_back(p); },
           [&](FingertipFrameEvent e) { c.errors.push_back(e); });
  }
  return c;
}

Bytes Packet(std::uint8_t command, const Bytes& data) {
  Bytes out(kFingertipMaxPacket);
  out.resize(EncodeFingertipPacket(command, data.data(), data.size(), out.data()));
  return out;
}

TactileFrame SampleFrame() {
  TactileFrame f;
  for (int i = 0; i < kFrameTaxels; ++i) f.s[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(1000 + 37 * i);
  f.d = {-1234, 567};
  return f;
}

TEST(FingertipProtocolTest, Crc8IsSmbusPolynomial07) {
  // CRC-8/SMBUS check value of "123456789"
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(FingertipCrc8(check, sizeof(check)), 0xF4);
  EXPECT_EQ(FingertipCrc8(check, 0), 0x00);
}

TEST(FingertipProtocolTest, CommandPacketsExactBytes) {
  // crc8 over command, length, data (values from an independent CRC-8/SMBUS computation)
  EXPECT_EQ(Packet(0x58, {0x0A}), (Bytes{0x9A, 0x56, 0x58, 0x01, 0x0A}));  // AUTOSEND 10 ms
  EXPECT_EQ(Packet(0x58, {0x00}), (Bytes{0x9A, 0x60, 0x58, 0x01, 0x00}));  // AUTOSEND stop
  EXPECT_EQ(Packet(0xE3, {}), (Bytes{0x9A, 0x7C, 0xE3, 0x00}));            // GET_VERSION
}

TEST(FingertipProtocolTest, OverlongDataIsRefused) {
  Bytes data(61, 0);
  std::uint8_t out[kFingertipMaxPacket + 8];
  EXPECT_EQ(EncodeFingertipPacket(0x61, data.data(), data.size(), out), 0u);
  EXPECT_EQ(EncodeFingertipPacket(0x61, data.data(), 60, out), 64u);
}

TEST(FingertipProtocolTest, DataSetBytesAreBigEndianRecords) {
  std::uint8_t out[kFingertipSetBytes];
  ASSERT_EQ(EncodeFingertipDataSet(SampleFrame(), 0x58, out), kFingertipSetBytes);
  // finger 0 static: 9A crc 58 39(57) 10 then 1000 = 03 E8, 1037 = 04 0D
  EXPECT_EQ(out[0], 0x9A);
  EXPECT_EQ(out[2], 0x58);
  EXPECT_EQ(out[3], 57);
  EXPECT_EQ(out[4], 0x10);
  EXPECT_EQ(out[5], 0x03);
  EXPECT_EQ(out[6], 0xE8);
  EXPECT_EQ(out[7], 0x04);
  EXPECT_EQ(out[8], 0x0D);
  // finger 1 static: type byte 0x14
  EXPECT_EQ(out[61 + 4], 0x14);
  // dynamic packet: 20 FB 2E (-1234) 24 02 37 (567)
  const std::uint8_t* d = out + 122;
  EXPECT_EQ(d[3], 6);
  EXPECT_EQ((Bytes{d + 4, d + 10}), (Bytes{0x20, 0xFB, 0x2E, 0x24, 0x02, 0x37}));
}

TEST(FingertipProtocolTest, DataSetRoundTripsThroughAnyChunking) {
  std::uint8_t out[kFingertipSetBytes];
  EncodeFingertipDataSet(SampleFrame(), 0x58, out);
  Bytes stream(out, out + kFingertipSetBytes);
  Bytes two = stream;
  two.insert(two.end(), stream.begin(), stream.end());  // two sets in one read
  for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{7}, std::size_t{64}, two.size()}) {
    FingertipReframer r(true);
    const Collected c = FeedChunks(r, two, chunk);
    ASSERT_EQ(c.packets.size(), 6u) << "chunk " << chunk;
    EXPECT_TRUE(c.errors.empty());
    FingertipSetAssembler a;
    int completed = 0;
    for (const auto& p : c.packets) {
      FingertipRecords rec;
      ASSERT_EQ(ParseFingertipRecords(p, rec), FingertipRecordError::kNone);
      if (a.Apply(rec)) ++completed;
    }
    EXPECT_EQ(completed, 2);
    EXPECT_EQ(a.frame().s, SampleFrame().s);
    EXPECT_EQ(a.frame().d, SampleFrame().d);
  }
}

TEST(FingertipProtocolTest, NoiseBeforeStartIsSkipped) {
  Bytes s = {0x00, 0x11, 0xFF};
  const Bytes p = Packet(0x61, {0x20, 0x00, 0x05});
  s.insert(s.end(), p.begin(), p.end());
  FingertipReframer r(true);
  const Collected c = FeedChunks(r, s, s.size());
  ASSERT_EQ(c.packets.size(), 1u);
  EXPECT_EQ(r.skipped_bytes(), 3u);
}

TEST(FingertipProtocolTest, BadCrcResyncsOnTheNextStartByte) {
  Bytes bad = Packet(0x61, {0x20, 0x00, 0x05});
  bad[1] ^= 0x55;
  const Bytes good = Packet(0x61, {0x24, 0x00, 0x07});
  Bytes s = bad;
  s.insert(s.end(), good.begin(), good.end());
  FingertipReframer strict(true);
  Collected c = FeedChunks(strict, s, 2);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0], FingertipFrameEvent::kBadCrc);
  ASSERT_EQ(c.packets.size(), 1u);
  EXPECT_EQ(c.packets[0].data[0], 0x24);
  // without the check (as the sensor's own SDKs) both pass
  FingertipReframer lax(false);
  c = FeedChunks(lax, s, 2);
  EXPECT_EQ(c.packets.size(), 2u);
  EXPECT_TRUE(c.errors.empty());
}

TEST(FingertipProtocolTest, PacketHiddenInsideABadOneIsFound) {
  // a bad packet whose data carries a whole good one: resync starts one byte after the bad start
  const Bytes good = Packet(0x61, {0x20, 0x01, 0x02});
  Bytes data = {0x00};
  data.insert(data.end(), good.begin(), good.end());
  Bytes bad = Packet(0x61, data);
  bad[1] ^= 0xFF;
  FingertipReframer r(true);
  const Collected c = FeedChunks(r, bad, bad.size());
  ASSERT_EQ(c.packets.size(), 1u);
  EXPECT_EQ(c.packets[0].data[1], 0x01);
}

TEST(FingertipProtocolTest, LengthAbove60IsDroppedAndTheStreamRecovers) {
  Bytes s = {0x9A, 0x00, 0x61, 61};
  const Bytes good = Packet(0x61, {0x20, 0x00, 0x09});
  s.insert(s.end(), good.begin(), good.end());
  FingertipReframer r(false);
  const Collected c = FeedChunks(r, s, 1);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_EQ(c.errors[0], FingertipFrameEvent::kBadLength);
  ASSERT_EQ(c.packets.size(), 1u);
  EXPECT_EQ(c.packets[0].data[2], 0x09);
}

TEST(FingertipProtocolTest, ShortReadWaitsForTheRest) {
  const Bytes p = Packet(0x61, {0x20, 0x00, 0x05});
  FingertipReframer r(true);
  Collected c = FeedChunks(r, Bytes(p.begin(), p.end() - 1), 64);
  EXPECT_TRUE(c.packets.empty());
  c = FeedChunks(r, Bytes(p.end() - 1, p.end()), 64);
  EXPECT_EQ(c.packets.size(), 1u);
}

TEST(FingertipProtocolTest, OtherRecordTypesAreParsedAndSkipped) {
  // accel f0 (6), gyro f1 (6), magnetometer (6), temperature (2), timestamp (2), dynamic f1
  const Bytes p = Packet(0x58, {0x30, 1, 2, 3, 4, 5, 6, 0x44, 1, 2, 3, 4, 5, 6, 0x50, 0, 0, 0, 0, 0, 0,
                                0x60, 0x0B, 0xB8, 0x70, 0x12, 0x34, 0x24, 0xFF, 0xFE});
  FingertipReframer r(true);
  const Collected c = FeedChunks(r, p, p.size());
  ASSERT_EQ(c.packets.size(), 1u);
  FingertipRecords rec;
  ASSERT_EQ(ParseFingertipRecords(c.packets[0], rec), FingertipRecordError::kNone);
  EXPECT_EQ(rec.other_records, 5);
  EXPECT_FALSE(rec.has_dynamic[0]);
  ASSERT_TRUE(rec.has_dynamic[1]);
  EXPECT_EQ(rec.dynamic[1], -2);
  EXPECT_TRUE(rec.closes_set());
}

TEST(FingertipProtocolTest, UnknownRecordTypeStopsTheParseKeepingWhatCameBefore) {
  FingertipPacket p;
  p.command = 0x58;
  const Bytes data = {0x20, 0x00, 0x11, 0x80, 0x01, 0x24, 0x00, 0x22};
  p.length = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), p.data.begin());
  FingertipRecords rec;
  std::uint8_t bad = 0;
  EXPECT_EQ(ParseFingertipRecords(p, rec, &bad), FingertipRecordError::kUnknownType);
  EXPECT_EQ(bad, 0x80);
  EXPECT_TRUE(rec.has_dynamic[0]);
  EXPECT_EQ(rec.dynamic[0], 0x11);
  EXPECT_FALSE(rec.has_dynamic[1]);
  EXPECT_STREQ(FingertipRecordErrorName(FingertipRecordError::kUnknownType), "unknown record type");
}

TEST(FingertipProtocolTest, TruncatedRecordAndBadFingerAreErrors) {
  FingertipPacket p;
  p.length = 20;
  p.data[0] = 0x10;  // static needs 56 bytes
  FingertipRecords rec;
  EXPECT_EQ(ParseFingertipRecords(p, rec), FingertipRecordError::kTruncated);
  p.length = 3;
  p.data = {0x28, 0x00, 0x01};  // finger 2
  EXPECT_EQ(ParseFingertipRecords(p, rec), FingertipRecordError::kBadFinger);
}

TEST(FingertipProtocolTest, FrameNeedsBothStaticsBeforeADynamicCloses) {
  FingertipSetAssembler a;
  FingertipRecords dyn;
  dyn.has_dynamic = {true, true};
  dyn.dynamic = {5, -5};
  EXPECT_FALSE(a.Apply(dyn));
  FingertipRecords s0;
  s0.has_static[0] = true;
  s0.static_values[0].fill(7);
  EXPECT_FALSE(a.Apply(s0));
  FingertipRecords s1;
  s1.has_static[1] = true;
  s1.static_values[1].fill(9);
  EXPECT_FALSE(a.Apply(s1));
  EXPECT_TRUE(a.Apply(dyn));
  EXPECT_EQ(a.frame().s[0], 7);
  EXPECT_EQ(a.frame().s[kTaxelsPerPad], 9);
  EXPECT_EQ(a.frame().d[1], -5);
  // statics hold until refreshed
  dyn.dynamic = {1, 2};
  EXPECT_TRUE(a.Apply(dyn));
  EXPECT_EQ(a.frame().s[kTaxelsPerPad], 9);
}

}  // namespace
}  // namespace slip::hw

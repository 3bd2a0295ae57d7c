#include "engine/hardware/ur/rtde_protocol.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace slip::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes Concat(const Bytes& a, const Bytes& b) {
  Bytes out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

// Feeds `bytes` in chunks of `chunk` and collects each package as type + payload.
std::vector<std::pair<char, Bytes>> Reframe(const Bytes& bytes, std::size_t chunk, RtdeReframer& r) {
  std::vector<std::pair<char, Bytes>> got;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t n = std::min(chunk, bytes.size() - pos);
    EXPECT_EQ(r.Feed(bytes.data() + pos, n), n);
    pos += n;
    RtdePackage p;
    while (r.Pop(p) == RtdeReframer::Next::kPackage) {
      got.emplace_back(static_cast<char>(p.type), Bytes(p.payload, p.payload + p.payload_size));
    }
  }
  return got;
}

RtdePackage View(const Bytes& package) {
  RtdePackage p;
  p.type = static_cast<RtdePackageType>(package.at(2));
  p.payload = package.data() + 3;
  p.payload_size = package.size() - 3;
  return p;
}

TEST(RtdeProtocolTest, RequestProtocolVersionHasTheGuidesBytes) {
  Bytes out;
  EncodeRequestProtocolVersion(out, 2);
  EXPECT_EQ(out, (Bytes{0x00, 0x05, 'V', 0x00, 0x02}));
  EXPECT_EQ(DecodeRequestProtocolVersion(View(out)), 2);
}

TEST(RtdeProtocolTest, ControllerVersionRoundTrip) {
  Bytes out;
  EncodeControllerVersion(out, {3, 15, 8, 106339});
  ASSERT_EQ(out.size(), 19u);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 19);
  EXPECT_EQ(out[2], 'v');
  EXPECT_EQ((Bytes(out.begin() + 3, out.begin() + 7)), (Bytes{0, 0, 0, 3}));
  const RtdeControllerVersion v = DecodeControllerVersion(View(out));
  EXPECT_EQ(v.major, 3u);
  EXPECT_EQ(v.minor, 15u);
  EXPECT_EQ(v.bugfix, 8u);
  EXPECT_EQ(v.build, 106339u);
}

TEST(RtdeProtocolTest, ControllerVersionOfWrongSizeIsAnError) {
  const Bytes bad{0x00, 0x07, 'v', 0, 0, 0, 3};
  try {
    DecodeControllerVersion(View(bad));
    FAIL();
  } catch (const RtdeError& e) {
    EXPECT_NE(std::string(e.what()).find("payload of 4 bytes, expected 16"), std::string::npos) << e.what();
  }
}

TEST(RtdeProtocolTest, SetupOutputsV2CarriesTheFrequencyV1DoesNot) {
  Bytes v2, v1;
  EncodeSetupOutputs(v2, 2, {125.0, {"timestamp", "actual_q"}});
  EncodeSetupOutputs(v1, 1, {125.0, {"timestamp", "actual_q"}});
  const std::string names = "timestamp,actual_q";
  EXPECT_EQ(v2.size(), 3 + 8 + names.size());
  EXPECT_EQ(v1.size(), 3 + names.size());
  // 125.0 as IEEE-754 big-endian: 40 5f 40 00 00 00 00 00
  EXPECT_EQ((Bytes(v2.begin() + 3, v2.begin() + 11)), (Bytes{0x40, 0x5f, 0x40, 0, 0, 0, 0, 0}));
  const RtdeSetupOutputs back = DecodeSetupOutputs(View(v2), 2);
  EXPECT_DOUBLE_EQ(back.frequency_hz, 125.0);
  EXPECT_EQ(back.names, (std::vector<std::string>{"timestamp", "actual_q"}));
  EXPECT_EQ(DecodeSetupOutputs(View(v1), 1).names, back.names);
}

TEST(RtdeProtocolTest, ATrailingCommaIsDroppedOtherEmptyNamesAreErrors) {
  EXPECT_EQ(SplitRtdeNames("a,b,", "x"), (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(SplitRtdeNames("a,,b", "x"), RtdeError);
  EXPECT_THROW(SplitRtdeNames("", "x"), RtdeError);
  EXPECT_THROW(SplitRtdeNames(",", "x"), RtdeError);
  EXPECT_THROW(SplitRtdeNames(std::string_view("a\0b", 3), "x"), RtdeError);
}

TEST(RtdeProtocolTest, SetupReplyWithIdAndNotFound) {
  Bytes out;
  EncodeSetupReply(out, RtdePackageType::kSetupInputs, true, {3, {"INT32", "NOT_FOUND", "IN_USE"}});
  EXPECT_EQ(out[3], 3);
  const RtdeSetupReply r = DecodeSetupReply(View(out), true);
  EXPECT_EQ(r.recipe_id, 3);
  EXPECT_EQ(r.types, (std::vector<std::string>{"INT32", "NOT_FOUND", "IN_USE"}));
  Bytes v1;
  EncodeSetupReply(v1, RtdePackageType::kSetupOutputs, false, {0, {"DOUBLE"}});
  EXPECT_EQ(v1, (Bytes{0, 9, 'O', 'D', 'O', 'U', 'B', 'L', 'E'}));
  EXPECT_EQ(DecodeSetupReply(View(v1), false).types, (std::vector<std::string>{"DOUBLE"}));
}

TEST(RtdeProtocolTest, TextMessageV2AndV1Forms) {
  Bytes v2;
  EncodeTextMessage(v2, {"hi", "src", 1});
  EXPECT_EQ(v2, (Bytes{0, 11, 'M', 2, 'h', 'i', 3, 's', 'r', 'c', 1}));
  const RtdeTextMessage m = DecodeTextMessage(View(v2), false);
  EXPECT_EQ(m.message, "hi");
  EXPECT_EQ(m.source, "src");
  EXPECT_EQ(m.level, 1);
  Bytes v1;
  EncodeTextMessageV1(v1, {"boot", "", 3});
  EXPECT_EQ(v1, (Bytes{0, 8, 'M', 3, 'b', 'o', 'o', 't'}));
  EXPECT_EQ(DecodeTextMessage(View(v1), true).message, "boot");
  const Bytes bad{0, 6, 'M', 9, 'h', 'i'};
  EXPECT_THROW(DecodeTextMessage(View(bad), false), RtdeError);
}

TEST(RtdeProtocolTest, AcceptedIsOneByte) {
  Bytes out;
  EncodeAccepted(out, RtdePackageType::kStart, true);
  EXPECT_EQ(out, (Bytes{0, 4, 'S', 1}));
  EXPECT_TRUE(DecodeAccepted(View(out)));
  const Bytes two{0, 5, 'S', 1, 1};
  EXPECT_THROW(DecodeAccepted(View(two)), RtdeError);
}

TEST(RtdeProtocolTest, DataValuesRoundTripEveryType) {
  const RtdeType types[] = {RtdeType::kVector6D, RtdeType::kVector3D, RtdeType::kVector6Int32,
                            RtdeType::kVector6Uint32, RtdeType::kDouble, RtdeType::kUint64,
                            RtdeType::kUint32, RtdeType::kInt32, RtdeType::kBool, RtdeType::kUint8};
  Bytes out;
  RtdeWriter w(out, RtdePackageType::kDataPackage);
  w.U8(7);
  const double in[6] = {1.5, -2.0, 3.0, 4.0, 5.0, 6.0};
  std::size_t size = 1;
  for (RtdeType t : types) {
    const double u[6] = {1, 2, 3, 4, 5, 250};
    const bool unsigned_type = t == RtdeType::kVector6Uint32 || t == RtdeType::kUint64 || t == RtdeType::kUint32 ||
                               t == RtdeType::kUint8 || t == RtdeType::kBool;
    w.Value(t, unsigned_type ? u : in);
    size += RtdeTypeSize(t);
  }
  ASSERT_EQ(w.Finish(), 3 + size);
  RtdeReader r(out.data() + 3, out.size() - 3);
  EXPECT_EQ(r.U8(), 7);
  double v[6];
  r.Value(RtdeType::kVector6D, v);
  EXPECT_EQ(v[0], 1.5);
  EXPECT_EQ(v[1], -2.0);
  r.Value(RtdeType::kVector3D, v);
  EXPECT_EQ(v[2], 3.0);
  r.Value(RtdeType::kVector6Int32, v);
  EXPECT_EQ(v[1], -2.0);
  r.Value(RtdeType::kVector6Uint32, v);
  EXPECT_EQ(v[5], 250.0);
  r.Value(RtdeType::kDouble, v);
  EXPECT_EQ(v[0], 1.5);
  r.Value(RtdeType::kUint64, v);
  EXPECT_EQ(v[0], 1.0);
  r.Value(RtdeType::kUint32, v);
  r.Value(RtdeType::kInt32, v);
  EXPECT_EQ(v[0], 1.0);
  r.Value(RtdeType::kBool, v);
  EXPECT_EQ(v[0], 1.0);
  r.Value(RtdeType::kUint8, v);
  EXPECT_EQ(v[0], 1.0);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.left(), 0u);
  r.U8();
  EXPECT_FALSE(r.ok());
}

TEST(RtdeProtocolTest, TypeNamesRoundTrip) {
  for (int i = 0; i < 10; ++i) {
    const auto t = static_cast<RtdeType>(i);
    EXPECT_EQ(ParseRtdeType(RtdeTypeName(t)), t);
  }
  EXPECT_FALSE(ParseRtdeType("NOT_FOUND"));
  EXPECT_EQ(RtdeTypeSize(RtdeType::kVector6D), 48u);
}

class ReframerTest : public ::testing::Test {
 protected:
  Bytes TwoPackages() {
    Bytes a, b;
    EncodeRequestProtocolVersion(a, 2);
    EncodeTextMessage(b, {"hello", "me", 3});
    return Concat(a, b);
  }
};

TEST_F(ReframerTest, TwoPackagesInOneRead) {
  RtdeReframer r;
  const auto got = Reframe(TwoPackages(), 1000, r);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first, 'V');
  EXPECT_EQ(got[0].second, (Bytes{0, 2}));
  EXPECT_EQ(got[1].first, 'M');
  EXPECT_EQ(r.buffered(), 0u);
}

TEST_F(ReframerTest, ByteByByteAndEverySplit) {
  const Bytes all = TwoPackages();
  for (std::size_t chunk = 1; chunk <= all.size(); ++chunk) {
    RtdeReframer r;
    const auto got = Reframe(all, chunk, r);
    ASSERT_EQ(got.size(), 2u) << "chunk " << chunk;
    EXPECT_EQ(got[1].second.size(), 1u + 5 + 1 + 2 + 1);
  }
}

TEST_F(ReframerTest, AHeaderAloneNeedsMore) {
  RtdeReframer r;
  const Bytes header{0, 10, 'U'};
  r.Feed(header.data(), header.size());
  RtdePackage p;
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kNeedMore);
  EXPECT_FALSE(r.failed());
}

TEST_F(ReframerTest, SizeBelowHeaderIsAnError) {
  RtdeReframer r;
  const Bytes bad{0, 2, 'U'};
  r.Feed(bad.data(), bad.size());
  RtdePackage p;
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kError);
  EXPECT_NE(std::string(r.error()).find("below the 3-byte header"), std::string::npos);
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kError);  // stays failed
}

TEST_F(ReframerTest, SizeAboveTheLimitIsAnError) {
  RtdeReframer r(1000);
  const Bytes big{0x10, 0x00, 'U'};
  r.Feed(big.data(), big.size());
  RtdePackage p;
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kError);
  EXPECT_NE(std::string(r.error()).find("above the limit of 1000"), std::string::npos) << r.error();
}

TEST_F(ReframerTest, UnknownTypeIsAnError) {
  RtdeReframer r;
  const Bytes bad{0, 3, 'X'};
  r.Feed(bad.data(), bad.size());
  RtdePackage p;
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kError);
  EXPECT_STREQ(r.error(), "rtde: unknown package type 0x58");
  r.Reset();
  EXPECT_FALSE(r.failed());
}

TEST_F(ReframerTest, AnEmptyPayloadPackage) {
  RtdeReframer r;
  Bytes start;
  EncodeEmpty(start, RtdePackageType::kStart);
  EXPECT_EQ(start, (Bytes{0, 3, 'S'}));
  const auto got = Reframe(start, 3, r);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].second.empty());
}

TEST_F(ReframerTest, ManyPackagesThroughASmallBuffer) {
  RtdeReframer r(64);
  Bytes stream;
  for (int i = 0; i < 500; ++i) {
    Bytes p;
    EncodeRequestProtocolVersion(p, static_cast<std::uint16_t>(i));
    stream = Concat(stream, p);
  }
  std::size_t pos = 0, count = 0;
  while (pos < stream.size()) {
    pos += r.Feed(stream.data() + pos, std::min<std::size_t>(37, stream.size() - pos));
    RtdePackage p;
    while (r.Pop(p) == RtdeReframer::Next::kPackage) {
      EXPECT_EQ(DecodeRequestProtocolVersion(p), count);
      ++count;
    }
  }
  EXPECT_EQ(count, 500u);
}

TEST_F(ReframerTest, SpaceAndCommitReadStraightIn) {
  RtdeReframer r;
  const Bytes all = TwoPackages();
  std::memcpy(r.space(), all.data(), all.size());
  r.Commit(all.size());
  RtdePackage p;
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kPackage);
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kPackage);
  EXPECT_EQ(r.Pop(p), RtdeReframer::Next::kNeedMore);
}

}  // namespace
}  // namespace slip::hw

// RtdeServer spoken to byte by byte over 127.0.0.1, and RtdeClient's v1 fallback against a scripted peer.
#include "engine/hardware/ur/rtde_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/hardware/net/tcp_listener.h"
#include "engine/hardware/ur/rtde_client.h"

namespace slip::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A raw RTDE peer: sends packages, reads them back re-framed.
class RawClient {
 public:
  // 3 s: a dropped SYN is retransmitted after 1 s
  explicit RawClient(std::uint16_t port) : stream_(TcpStream::Connect("127.0.0.1", port, 3.0)) {}
  void Send(const Bytes& package) { ASSERT_TRUE(stream_.WriteAll(package.data(), package.size(), 1.0)); }
  void SendRaw(const std::string& bytes) { ASSERT_TRUE(stream_.WriteAll(bytes.data(), bytes.size(), 1.0)); }
  // The next package's type and payload; type 0 on timeout, -1 when the server closed.
  std::pair<int, Bytes> Next(double timeout_s = 1.0) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      RtdePackage p;
      if (reframer_.Pop(p) == RtdeReframer::Next::kPackage) {
        return {static_cast<int>(p.type), Bytes(p.payload, p.payload + p.payload_size)};
      }
      const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0) return {0, {}};
      const auto n = stream_.ReadSome(reframer_.space(), reframer_.space_size(), left);
      if (n < 0) return {-1, {}};
      reframer_.Commit(static_cast<std::size_t>(n));
    }
  }
  std::pair<int, Bytes> Request(const Bytes& package) {
    Send(package);
    return Next();
  }

 private:
  TcpStream stream_;
  RtdeReframer reframer_;
};

Bytes Version(std::uint16_t v) {
  Bytes out;
  EncodeRequestProtocolVersion(out, v);
  return out;
}
Bytes Outputs(int protocol, double hz, const std::vector<std::string>& names) {
  Bytes out;
  EncodeSetupOutputs(out, protocol, {hz, names});
  return out;
}
Bytes Inputs(const std::vector<std::string>& names) {
  Bytes out;
  EncodeSetupInputs(out, names);
  return out;
}
Bytes Empty(RtdePackageType type) {
  Bytes out;
  EncodeEmpty(out, type);
  return out;
}
RtdeSetupReply Reply(const std::pair<int, Bytes>& got, bool with_id) {
  RtdePackage p{static_cast<RtdePackageType>(got.first), got.second.data(), got.second.size()};
  return DecodeSetupReply(p, with_id);
}

class RtdeServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RtdeServerConfig c;
    c.port = 0;
    c.log = [this](const std::string& line) {
      std::lock_guard<std::mutex> lock(mutex_);
      log_.push_back(line);
    };
    server_ = std::make_unique<RtdeServer>(c);
    server_->Start();
  }
  bool LogHas(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& l : log_) {
      if (l.find(text) != std::string::npos) return true;
    }
    return false;
  }
  RtdeOutputSnapshot Snapshot(double t) {
    RtdeOutputSnapshot s;
    s.arm.timestamp = t;
    s.arm.actual_q = {1, 2, 3, 4, 5, 6};
    s.arm.robot_mode = 7;
    s.output_ints[24] = 1;
    return s;
  }

  // the log outlives the server, whose thread writes to it
  std::mutex mutex_;
  std::vector<std::string> log_;
  std::unique_ptr<RtdeServer> server_;
};

TEST_F(RtdeServerTest, V2HandshakeRecipeAndData) {
  RawClient c(server_->port());
  auto v = c.Request(Version(2));
  ASSERT_EQ(v.first, 'V');
  EXPECT_EQ(v.second, Bytes{1});
  auto ver = c.Request(Empty(RtdePackageType::kGetUrControlVersion));
  ASSERT_EQ(ver.first, 'v');
  EXPECT_EQ(ver.second.size(), 16u);
  const RtdeSetupReply o =
      Reply(c.Request(Outputs(2, 125, {"timestamp", "actual_q", "robot_mode", "output_int_register_24"})), true);
  EXPECT_EQ(o.recipe_id, 1);
  EXPECT_EQ(o.types, (std::vector<std::string>{"DOUBLE", "VECTOR6D", "INT32", "INT32"}));
  EXPECT_EQ(c.Request(Empty(RtdePackageType::kStart)).second, Bytes{1});
  server_->Publish(Snapshot(42.5));
  const auto u = c.Next();
  ASSERT_EQ(u.first, 'U');
  ASSERT_EQ(u.second.size(), 1u + 8 + 48 + 4 + 4);
  RtdeReader r(u.second.data(), u.second.size());
  EXPECT_EQ(r.U8(), 1);
  EXPECT_EQ(r.F64(), 42.5);
  EXPECT_EQ(r.F64(), 1.0);
  for (int i = 0; i < 5; ++i) r.F64();
  EXPECT_EQ(r.I32(), 7);
  EXPECT_EQ(r.I32(), 1);
  EXPECT_EQ(c.Request(Empty(RtdePackageType::kPause)).second, Bytes{1});
  server_->Publish(Snapshot(43));
  EXPECT_EQ(c.Next(0.1).first, 0);  // paused: nothing
}

TEST_F(RtdeServerTest, NotFoundFieldsInvalidateTheRecipe) {
  RawClient c(server_->port());
  c.Request(Version(2));
  const RtdeSetupReply o = Reply(c.Request(Outputs(2, 125, {"timestamp", "no_such_field", "actual_qd"})), true);
  EXPECT_EQ(o.recipe_id, 0);
  EXPECT_EQ(o.types, (std::vector<std::string>{"DOUBLE", "NOT_FOUND", "VECTOR6D"}));
  EXPECT_EQ(c.Request(Empty(RtdePackageType::kStart)).second, Bytes{0});  // nothing to start
  const RtdeSetupReply i = Reply(c.Request(Inputs({"actual_q"})), true);  // an output is no input
  EXPECT_EQ(i.types, std::vector<std::string>{"NOT_FOUND"});
}

TEST_F(RtdeServerTest, V1HasNoFrequencyAndNoRecipeIds) {
  RawClient c(server_->port());
  EXPECT_EQ(c.Request(Version(1)).second, Bytes{1});
  const RtdeSetupReply o = Reply(c.Request(Outputs(1, 0, {"timestamp"})), false);
  EXPECT_EQ(o.types, std::vector<std::string>{"DOUBLE"});
  c.Request(Empty(RtdePackageType::kStart));
  server_->Publish(Snapshot(50));
  const auto u = c.Next();
  ASSERT_EQ(u.first, 'U');
  EXPECT_EQ(u.second.size(), 8u);
}

TEST_F(RtdeServerTest, UnknownProtocolVersionIsRefused) {
  RawClient c(server_->port());
  EXPECT_EQ(c.Request(Version(3)).second, Bytes{0});
}

TEST_F(RtdeServerTest, InputRecipeIdsArePerConnectionAndFieldsHaveOneOwner) {
  RawClient a(server_->port());
  a.Request(Version(2));
  EXPECT_EQ(Reply(a.Request(Inputs({"input_int_register_24", "input_double_register_24"})), true).recipe_id, 1);
  // ur_rtde's pattern: the same connection uses a field in several recipes
  EXPECT_EQ(Reply(a.Request(Inputs({"input_int_register_24"})), true).recipe_id, 2);
  {
    RawClient b(server_->port());
    b.Request(Version(2));
    const RtdeSetupReply taken = Reply(b.Request(Inputs({"input_int_register_30", "input_int_register_24"})), true);
    EXPECT_EQ(taken.recipe_id, 0);
    EXPECT_EQ(taken.types, (std::vector<std::string>{"INT32", "IN_USE"}));
    EXPECT_EQ(Reply(b.Request(Inputs({"input_int_register_30"})), true).recipe_id, 1);
  }
  EXPECT_TRUE(LogHas("IN_USE"));
}

TEST_F(RtdeServerTest, AFieldIsFreeAgainWhenItsOwnerLeaves) {
  {
    RawClient a(server_->port());
    a.Request(Version(2));
    EXPECT_EQ(Reply(a.Request(Inputs({"input_int_register_24"})), true).recipe_id, 1);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (server_->connections() > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  RawClient b(server_->port());
  b.Request(Version(2));
  EXPECT_EQ(Reply(b.Request(Inputs({"input_int_register_24"})), true).recipe_id, 1);
}

TEST_F(RtdeServerTest, TrailingCommaStartPauseInputsStartAsURCLDoes) {
  RawClient c(server_->port());
  c.Request(Version(2));
  Bytes o;
  RtdeWriter w(o, RtdePackageType::kSetupOutputs);
  w.F64(125.0);
  w.Bytes("timestamp,actual_q,");
  w.Finish();
  EXPECT_EQ(Reply(c.Request(o), true).types.size(), 2u);
  EXPECT_EQ(c.Request(Empty(RtdePackageType::kStart)).second, Bytes{1});
  server_->Publish(Snapshot(45));
  EXPECT_EQ(c.Next().first, 'U');
  // URCL pauses; data in flight may arrive before the reply
  c.Send(Empty(RtdePackageType::kPause));
  auto p = c.Next();
  while (p.first == 'U') p = c.Next();
  EXPECT_EQ(p.first, 'P');
  EXPECT_EQ(Reply(c.Request(Inputs({"speed_slider_mask", "speed_slider_fraction"})), true).recipe_id, 1);
  EXPECT_EQ(c.Request(Empty(RtdePackageType::kStart)).second, Bytes{1});
}

TEST_F(RtdeServerTest, InputsReachTheRegistersAndLockStep) {
  RawClient c(server_->port());
  c.Request(Version(2));
  Reply(c.Request(Outputs(2, 125, {"timestamp"})), true);
  Reply(c.Request(Inputs({"input_int_register_25", "input_double_register_26"})), true);
  c.Request(Empty(RtdePackageType::kStart));
  EXPECT_TRUE(server_->WaitForInputs(0.0));  // it has not streamed yet: no wait
  Bytes u;
  RtdeWriter w(u, RtdePackageType::kDataPackage);
  w.U8(1);
  w.I32(-7);
  w.F64(0.25);
  w.Finish();
  c.Send(u);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (server_->inputs_received() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(server_->WaitForInputs(0.0));
  EXPECT_EQ(server_->inputs().ints[25], -7);
  EXPECT_EQ(server_->inputs().doubles[26], 0.25);
  server_->Publish(Snapshot(1));
  EXPECT_FALSE(server_->WaitForInputs(0.05));  // now it streams: the next cycle waits for it
  c.Send(u);
  EXPECT_TRUE(server_->WaitForInputs(1.0));
  EXPECT_EQ(server_->inputs_received(), 2u);
}

TEST_F(RtdeServerTest, BadInputPackagesAreIgnoredAndLoggedOnce) {
  RawClient c(server_->port());
  c.Request(Version(2));
  Reply(c.Request(Inputs({"input_int_register_25"})), true);
  c.Request(Empty(RtdePackageType::kStart));
  Bytes u;
  RtdeWriter w(u, RtdePackageType::kDataPackage);
  w.U8(9);
  w.I32(1);
  w.Finish();
  c.Send(u);
  c.Send(u);
  EXPECT_EQ(c.Request(Empty(RtdePackageType::kPause)).first, 'P');  // still served
  EXPECT_TRUE(LogHas("unknown recipe id"));
  EXPECT_EQ(server_->inputs_received(), 0u);
}

TEST_F(RtdeServerTest, GarbageDropsTheConnectionWithOneLogLine) {
  RawClient c(server_->port());
  c.SendRaw(std::string("\x00\x03X", 3));
  EXPECT_EQ(c.Next().first, -1);
  EXPECT_TRUE(LogHas("unknown package type 0x58"));
  RawClient d(server_->port());
  d.SendRaw(std::string("\x00\x01V", 3));
  EXPECT_EQ(d.Next().first, -1);
  RawClient e(server_->port());
  const Bytes short_version{0, 4, 'V', 2};
  e.Send(short_version);
  EXPECT_EQ(e.Next().first, -1);
  EXPECT_TRUE(LogHas("payload of 1 bytes, expected 2"));
}

TEST_F(RtdeServerTest, FrequencyDividesTheControlRate) {
  RawClient c(server_->port());
  c.Request(Version(2));
  Reply(c.Request(Outputs(2, 62.5, {"timestamp"})), true);
  c.Request(Empty(RtdePackageType::kStart));
  for (int i = 0; i < 10; ++i) server_->Publish(Snapshot(i));
  int packages = 0;
  while (c.Next(0.1).first == 'U') ++packages;
  EXPECT_EQ(packages, 5);
}

TEST_F(RtdeServerTest, NothingUnsolicitedBeforeStart) {
  RawClient c(server_->port());
  c.Request(Version(2));
  Reply(c.Request(Outputs(2, 125, {"timestamp"})), true);
  server_->Publish(Snapshot(1));
  EXPECT_EQ(c.Next(0.1).first, 0);
}

// A scripted controller that speaks only protocol v1.
TEST(RtdeClientTest, FallsBackToProtocolV1) {
  TcpListener listener = TcpListener::Bind("127.0.0.1", 0);
  std::thread peer([&] {
    TcpStream s;
    ASSERT_TRUE(listener.Accept(s, 2.0));
    RtdeReframer r;
    Bytes out;
    auto next = [&]() -> RtdePackage {
      RtdePackage p;
      while (r.Pop(p) != RtdeReframer::Next::kPackage) {
        const auto n = s.ReadSome(r.space(), r.space_size(), 2.0);
        if (n <= 0) return RtdePackage{};
        r.Commit(static_cast<std::size_t>(n));
      }
      return p;
    };
    RtdePackage p = next();
    EncodeAccepted(out, RtdePackageType::kRequestProtocolVersion, DecodeRequestProtocolVersion(p) == 1);
    s.WriteAll(out.data(), out.size(), 1.0);
    p = next();
    EncodeAccepted(out, RtdePackageType::kRequestProtocolVersion, DecodeRequestProtocolVersion(p) == 1);
    s.WriteAll(out.data(), out.size(), 1.0);
    p = next();  // v1 output setup: names only
    const RtdeSetupOutputs o = DecodeSetupOutputs(p, 1);
    EncodeTextMessageV1(out, {"v1 robot", "", 3});
    s.WriteAll(out.data(), out.size(), 1.0);
    EncodeSetupReply(out, RtdePackageType::kSetupOutputs, false, {0, {"DOUBLE"}});
    s.WriteAll(out.data(), out.size(), 1.0);
    EXPECT_EQ(o.names, std::vector<std::string>{"timestamp"});
    next();  // start
    EncodeAccepted(out, RtdePackageType::kStart, true);
    s.WriteAll(out.data(), out.size(), 1.0);
    RtdeWriter w(out, RtdePackageType::kDataPackage);
    w.F64(41.0);
    w.Finish();
    s.WriteAll(out.data(), out.size(), 1.0);
    next();  // until the client closes
  });
  std::vector<std::string> lines;
  RtdeClient client([&](const char* line) { lines.emplace_back(line); });
  client.Connect("127.0.0.1", listener.port(), 2.0);
  EXPECT_EQ(client.protocol(), 1);
  client.SetupOutputs({"timestamp"}, 125);
  client.Start();
  double values[6] = {};
  EXPECT_EQ(client.ReceiveData(values, 2.0), RtdeClient::Receive::kData) << client.error();
  EXPECT_EQ(values[0], 41.0);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("robot says (info): v1 robot"), std::string::npos) << lines[0];
  client.Close();
  peer.join();
}

TEST(RtdeClientTest, NotFoundIsAClearError) {
  RtdeServerConfig c;
  c.port = 0;
  c.log = [](const std::string&) {};
  RtdeServer server(c);
  server.Start();
  RtdeClient client([](const char*) {});
  client.Connect("127.0.0.1", server.port(), 2.0);
  try {
    client.SetupOutputs({"timestamp", "actual_Q", "bogus"}, 125);
    FAIL();
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("output recipe: fields NOT_FOUND: actual_Q, bogus"), std::string::npos)
        << e.what();
  }
}

TEST(RtdeClientTest, AMalformedPackageFailsEvenWhenANewerOneFollowsInTheSameRead) {
  RtdeServerConfig c;
  c.port = 0;
  c.log = [](const std::string&) {};
  RtdeServer server(c);
  server.Start();
  RtdeClient client([](const char*) {});
  client.Connect("127.0.0.1", server.port(), 2.0);
  client.SetupOutputs({"timestamp"}, 125);
  client.Start();
  RtdeOutputSnapshot snapshot;
  snapshot.arm.timestamp = 42.0;
  server.Publish(snapshot);
  double values[6] = {};
  ASSERT_EQ(client.ReceiveData(values, 2.0), RtdeClient::Receive::kData) << client.error();
  // a data package of 4 value bytes (recipe id 1), then a good one, both waiting when the client reads
  server.SendRaw({0x00, 0x08, 0x55, 0x01, 0xDE, 0xAD, 0xBE, 0xEF});
  server.Publish(snapshot);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(client.ReceiveData(values, 2.0), RtdeClient::Receive::kFailed);
  EXPECT_NE(std::string(client.error()).find("data package of the wrong size"), std::string::npos) << client.error();
}

}  // namespace
}  // namespace slip::hw

namespace slip::hw {
namespace {

// Random and mutated byte streams from many clients: each is answered or dropped, the server keeps
// serving a well-behaved client, and nothing crashes.
TEST_F(RtdeServerTest, SurvivesRandomBytesFromManyClients) {
  std::vector<Bytes> seeds = {Version(2), Version(1), Empty(RtdePackageType::kGetUrControlVersion),
                              Outputs(2, 125, {"timestamp", "actual_q"}), Outputs(1, 0, {"bogus"}),
                              Inputs({"input_int_register_40", "input_double_register_40"}),
                              Empty(RtdePackageType::kStart), Empty(RtdePackageType::kPause)};
  std::uint32_t state = 12345;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int client = 0; client < 24; ++client) {
    RawClient c(server_->port());
    Bytes stream;
    for (int k = 0; k < 6; ++k) {
      const Bytes& s = seeds[next() % seeds.size()];
      stream.insert(stream.end(), s.begin(), s.end());
    }
    for (int e = 0; e < 1 + client % 3; ++e) stream[next() % stream.size()] = static_cast<std::uint8_t>(next());
    c.Send(stream);
    server_->Publish(Snapshot(client));
  }
  RawClient good(server_->port());
  EXPECT_EQ(good.Request(Version(2)).second, Bytes{1});
  EXPECT_EQ(Reply(good.Request(Outputs(2, 125, {"timestamp"})), true).recipe_id, 1);
  EXPECT_EQ(good.Request(Empty(RtdePackageType::kStart)).second, Bytes{1});
  server_->Publish(Snapshot(99));
  EXPECT_EQ(good.Next().first, 'U');
}

}  // namespace
}  // namespace slip::hw

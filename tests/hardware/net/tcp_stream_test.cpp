#include "engine/hardware/net/tcp_stream.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "engine/hardware/hardware_links.h"
#include "engine/hardware/net/tcp_listener.h"

namespace slip::hw {
namespace {

struct Pair {
  TcpListener listener;
  TcpStream client;
  TcpStream server;
};

Pair Connected() {
  Pair p;
  p.listener = TcpListener::Bind("127.0.0.1", 0);
  p.client = TcpStream::Connect("127.0.0.1", p.listener.port(), 3.0);
  EXPECT_TRUE(p.listener.Accept(p.server, 3.0)) << p.listener.error();
  return p;
}

TEST(TcpStreamTest, BytesGoBothWays) {
  Pair p = Connected();
  ASSERT_TRUE(p.client.WriteAll("hello", 5, 1.0));
  char buf[16] = {};
  std::ptrdiff_t got = 0;
  while (got < 5) {
    const auto n = p.server.ReadSome(buf + got, sizeof(buf) - got, 1.0);
    ASSERT_GT(n, 0) << p.server.error();
    got += n;
  }
  EXPECT_EQ(std::string(buf, 5), "hello");
  ASSERT_TRUE(p.server.WriteAll("ok", 2, 1.0));
  EXPECT_EQ(p.client.ReadSome(buf, sizeof(buf), 1.0), 2);
  EXPECT_EQ(std::string(p.server.peer()).rfind("127.0.0.1:", 0), 0u);
}

TEST(TcpStreamTest, ReadTimesOutWithZero) {
  Pair p = Connected();
  char buf[4];
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(p.client.ReadSome(buf, sizeof(buf), 0.05), 0);
  EXPECT_STREQ(p.client.error(), "");
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(45));
  EXPECT_EQ(p.client.ReadSome(buf, sizeof(buf), 0.0), 0);
}

TEST(TcpStreamTest, PeerCloseIsMinusOneWithReason) {
  Pair p = Connected();
  p.server.Close();
  char buf[4];
  EXPECT_EQ(p.client.ReadSome(buf, sizeof(buf), 1.0), -1);
  EXPECT_NE(std::string(p.client.error()).find("connection closed by peer"), std::string::npos) << p.client.error();
}

TEST(TcpStreamTest, WriteToClosedPeerFailsWithErrnoText) {
  Pair p = Connected();
  p.server.Close();
  std::vector<char> big(1 << 16, 'x');
  bool ok = true;
  for (int i = 0; i < 50 && ok; ++i) ok = p.client.WriteAll(big.data(), big.size(), 1.0);
  EXPECT_FALSE(ok);
  EXPECT_NE(std::string(p.client.error()).find("send"), std::string::npos) << p.client.error();
}

TEST(TcpStreamTest, LargeWriteArrivesWhole) {
  Pair p = Connected();
  std::vector<char> data(1 << 20);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>(i * 7);
  std::thread writer([&] { EXPECT_TRUE(p.client.WriteAll(data.data(), data.size(), 5.0)) << p.client.error(); });
  std::vector<char> got;
  char buf[4096];
  while (got.size() < data.size()) {
    const auto n = p.server.ReadSome(buf, sizeof(buf), 2.0);
    ASSERT_GT(n, 0) << p.server.error();
    got.insert(got.end(), buf, buf + n);
  }
  writer.join();
  EXPECT_EQ(got, data);
}

TEST(TcpStreamTest, ConnectRefusedIsOneLine) {
  std::uint16_t port = 0;
  {
    TcpListener l = TcpListener::Bind("127.0.0.1", 0);
    port = l.port();
  }
  try {
    TcpStream::Connect("127.0.0.1", port, 1.0);
    FAIL() << "connected to a closed port";
  } catch (const HardwareError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << what;
    EXPECT_NE(what.find("refused"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(TcpStreamTest, ClosedStreamReportsNotConnected) {
  TcpStream s;
  char buf[1];
  EXPECT_EQ(s.ReadSome(buf, 1, 0.0), -1);
  EXPECT_FALSE(s.WriteAll("x", 1, 0.0));
  EXPECT_NE(std::string(s.error()).find("not connected"), std::string::npos);
}

}  // namespace
}  // namespace slip::hw

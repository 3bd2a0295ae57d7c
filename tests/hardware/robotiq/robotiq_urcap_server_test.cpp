// RobotiqUrcapServer on 127.0.0.1 (port picked by the OS), driven by raw socket clients.
#include "engine/hardware/robotiq/robotiq_urcap_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "engine/hardware/net/tcp_stream.h"

namespace slip::hw {
namespace {

RobotiqGripperStatus Active() {
  RobotiqGripperStatus s;
  s.g_act = 1;
  s.g_sta = 3;
  return s;
}

RobotiqUrcapServerConfig AnyPort() {
  RobotiqUrcapServerConfig c;
  c.port = 0;
  return c;
}

// Sends `text`, returns what came back within `wait_s` [s].
std::string Exchange(TcpStream& s, const std::string& text, double wait_s) {
  EXPECT_TRUE(s.WriteAll(text.data(), text.size(), 1.0));
  std::string got;
  char buf[256];
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (std::chrono::steady_clock::now() < end) {
    const std::ptrdiff_t n = s.ReadSome(buf, sizeof(buf), 0.01);
    if (n < 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  return got;
}

TEST(RobotiqUrcapServerTest, ClientsComeAndGo) {
  GripperRegisterBank bank;
  bank.SetStatus(Active());
  RobotiqUrcapServer server(bank, AnyPort());
  for (int i = 0; i < 20; ++i) {
    TcpStream s = TcpStream::Connect("127.0.0.1", static_cast<std::uint16_t>(server.port()), 1.0);
    ASSERT_EQ(Exchange(s, "GET STA\n", 0.05), "STA 3\n");
  }
  EXPECT_EQ(server.counters().connections, 20u);
  EXPECT_EQ(server.counters().gets, 20u);
}

TEST(RobotiqUrcapServerTest, BatchOfGetsAnsweredInOrderAndBadLinesUnanswered) {
  GripperRegisterBank bank;
  RobotiqGripperStatus s = Active();
  s.g_po = 42;
  bank.SetStatus(s);
  RobotiqUrcapServer server(bank, AnyPort());
  TcpStream c = TcpStream::Connect("127.0.0.1", static_cast<std::uint16_t>(server.port()), 1.0);
  EXPECT_EQ(Exchange(c, "GET STA\nGET POS\nGET ACT\n", 0.1), "STA 3\nPOS 42\nACT 1\n");
  EXPECT_EQ(Exchange(c, "SET POS 300\nHELLO\n" + std::string(300, 'X') + "\nGET OBJ\n", 0.1), "OBJ 0\n");
  EXPECT_EQ(server.counters().bad_lines, 3u);
  EXPECT_EQ(server.counters().gets, 4u);
  EXPECT_EQ(bank.request_writes(), 0u);
}

TEST(RobotiqUrcapServerTest, StopClosesClientsAndABusyPortIsOneLine) {
  GripperRegisterBank bank;
  RobotiqUrcapServer server(bank, AnyPort());
  TcpStream c = TcpStream::Connect("127.0.0.1", static_cast<std::uint16_t>(server.port()), 1.0);
  RobotiqUrcapServerConfig taken;
  taken.port = server.port();
  try {
    RobotiqUrcapServer second(bank, taken);
    FAIL() << "bound a port in use";
  } catch (const HardwareError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("urcap server: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("Address already in use"), std::string::npos) << e.what();
  }
  server.Stop();
  char buf[8];
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  std::ptrdiff_t n = 0;
  while ((n = c.ReadSome(buf, sizeof(buf), 0.05)) == 0 && std::chrono::steady_clock::now() < end) {
  }
  EXPECT_EQ(n, -1);  // the server closed the connection
}

}  // namespace
}  // namespace slip::hw

// RobotiqUrcapLink against RobotiqUrcapServer on 127.0.0.1 (port picked by the OS).
#include "engine/hardware/robotiq/robotiq_urcap_link.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "engine/hardware/net/tcp_listener.h"
#include "engine/hardware/net/tcp_stream.h"
#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/robotiq/robotiq_urcap_server.h"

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

RobotiqUrcapLinkConfig Config(int port) {
  RobotiqUrcapLinkConfig c;
  c.port = port;
  c.timeout_s = 0.5;
  c.activation_timeout_s = 2.0;
  return c;
}

std::string ConnectError(RobotiqUrcapLink& link) {
  try {
    link.Connect();
  } catch (const HardwareError& e) {
    return e.what();
  }
  return "";
}

// Sends `text`, returns what came back within `wait_s` [s].
std::string Exchange(TcpStream& s, const std::string& text, double wait_s = 0.3) {
  EXPECT_TRUE(s.WriteAll(text.data(), text.size(), 1.0));
  std::string got;
  char buf[256];
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (std::chrono::steady_clock::now() < end) {
    const std::ptrdiff_t n = s.ReadSome(buf, sizeof(buf), 0.02);
    if (n < 0) break;
    got.append(buf, static_cast<std::size_t>(n));
  }
  return got;
}

TEST(RobotiqUrcapLinkTest, ActivatesThenWritesAndReads) {
  GripperRegisterBank bank;
  RobotiqUrcapServer server(bank, AnyPort());
  ASSERT_GT(server.port(), 0);
  std::atomic<bool> stop{false};
  std::thread activator([&] {
    while (!stop && bank.Request().r_act != 1) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    bank.SetStatus(Active());
  });
  RobotiqUrcapLink link(Config(server.port()));
  link.Connect();
  stop = true;
  activator.join();
  EXPECT_EQ(bank.request_writes(), 2u);  // SET ACT 0 ATR 0, SET ACT 1

  RobotiqGripperRequest r;
  r.r_pr = 220;
  r.r_sp = 5;
  r.r_fr = 40;
  ASSERT_TRUE(link.WriteRequest(r)) << link.failure_reason();
  const RobotiqGripperRequest got = bank.Request();
  EXPECT_EQ(got.r_act, 1);
  EXPECT_EQ(got.r_gto, 1);
  EXPECT_EQ(got.r_pr, 220);
  EXPECT_EQ(got.r_sp, 5);
  EXPECT_EQ(got.r_fr, 40);

  RobotiqGripperStatus s = Active();
  s.g_gto = 1;
  s.g_obj = 2;
  s.g_pr = 220;
  s.g_po = 201;
  s.g_flt = 0;
  bank.SetStatus(s);
  RobotiqGripperStatus out;
  ASSERT_TRUE(link.ReadStatus(out)) << link.failure_reason();
  EXPECT_EQ(out.g_obj, 2);
  EXPECT_EQ(out.g_po, 201);
  EXPECT_EQ(out.g_pr, 220);
  EXPECT_EQ(out.g_gto, 1);
  EXPECT_EQ(server.counters().bad_lines, 0u);
  EXPECT_EQ(server.counters().connections, 1u);
}

TEST(RobotiqUrcapLinkTest, AScriptStyleClientBesideTheLink) {
  GripperRegisterBank bank;
  bank.SetStatus(Active());
  RobotiqUrcapServer server(bank, AnyPort());
  RobotiqUrcapLink link(Config(server.port()));
  link.Connect();
  EXPECT_EQ(bank.request_writes(), 0u);  // already active: not re-activated
  TcpStream script = TcpStream::Connect("127.0.0.1", static_cast<std::uint16_t>(server.port()), 1.0);
  EXPECT_EQ(Exchange(script, "SET POS 100 GTO 1\n"), "ack");
  EXPECT_EQ(Exchange(script, "GET PRE\nGET STA\n"), "PRE 0\nSTA 3\n");
  EXPECT_EQ(Exchange(script, "SET XYZ 1\nGET ACT\n"), "ACT 1\n");  // a bad line gets no answer
  EXPECT_EQ(server.counters().bad_lines, 1u);
  EXPECT_EQ(bank.Request().r_pr, 100);
  RobotiqGripperStatus out;
  ASSERT_TRUE(link.ReadStatus(out)) << link.failure_reason();
  EXPECT_EQ(server.counters().connections, 2u);
}

TEST(RobotiqUrcapLinkTest, ServerGoneIsFalseWithOneLineReasonAndStaysFailed) {
  GripperRegisterBank bank;
  bank.SetStatus(Active());
  auto server = std::make_unique<RobotiqUrcapServer>(bank, AnyPort());
  const int port = server->port();
  RobotiqUrcapLink link(Config(port));
  link.Connect();
  server->Stop();
  RobotiqGripperStatus out;
  EXPECT_FALSE(link.ReadStatus(out));
  const std::string reason = link.failure_reason();
  EXPECT_EQ(reason.rfind("gripper urcap 127.0.0.1:" + std::to_string(port) + ": read status: ", 0), 0u) << reason;
  EXPECT_EQ(reason.find('\n'), std::string::npos);
  EXPECT_FALSE(link.WriteRequest(RobotiqGripperRequest{}));
  EXPECT_EQ(std::string(link.failure_reason()), reason);
  server.reset();
  link.Disconnect();
  const std::string refused = ConnectError(link);
  EXPECT_NE(refused.find("Connection refused"), std::string::npos) << refused;
  EXPECT_EQ(refused.rfind("gripper urcap 127.0.0.1:" + std::to_string(port) + ": ", 0), 0u) << refused;
}

TEST(RobotiqUrcapLinkTest, UnreadableAnswerFailsConnect) {
  TcpListener fake = TcpListener::Bind("127.0.0.1", 0);
  std::thread peer([&] {
    TcpStream s;
    ASSERT_TRUE(fake.Accept(s, 2.0));
    char buf[256];
    std::string got;
    while (got.size() < 56) {  // the seven GETs
      const std::ptrdiff_t n = s.ReadSome(buf, sizeof(buf), 1.0);
      if (n <= 0) return;
      got.append(buf, static_cast<std::size_t>(n));
    }
    const std::string answer = "STA ?\nOBJ 0\nFLT 0\nPRE 0\nPOS 0\nGTO 0\nACT 1\n";
    s.WriteAll(answer.data(), answer.size(), 1.0);
    s.ReadSome(buf, sizeof(buf), 1.0);
  });
  RobotiqUrcapLink link(Config(fake.port()));
  const std::string msg = ConnectError(link);
  peer.join();
  EXPECT_EQ(msg, "gripper urcap 127.0.0.1:" + std::to_string(fake.port()) +
                     ": read status: value unreadable (?) in answer 'STA ?'");
}

TEST(RobotiqUrcapLinkTest, AckWithANewlineAndAWrongAck) {
  // a URCap version that ends ack with a newline, then one that answers something else
  TcpListener fake = TcpListener::Bind("127.0.0.1", 0);
  std::thread peer([&] {
    TcpStream s;
    ASSERT_TRUE(fake.Accept(s, 2.0));
    char buf[256];
    std::string got;
    auto await = [&](const std::string& what) {
      while (got.find(what) == std::string::npos) {
        const std::ptrdiff_t n = s.ReadSome(buf, sizeof(buf), 1.0);
        if (n <= 0) return false;
        got.append(buf, static_cast<std::size_t>(n));
      }
      got.clear();
      return true;
    };
    const std::string status = "STA 3\nOBJ 0\nFLT 0\nPRE 0\nPOS 0\nGTO 0\nACT 1\n";
    if (!await("GET ACT\n")) return;
    s.WriteAll(status.data(), status.size(), 1.0);
    if (!await("GTO 1\n")) return;
    s.WriteAll("ack\n", 4, 1.0);
    if (!await("GET ACT\n")) return;
    s.WriteAll(status.data(), status.size(), 1.0);
    if (!await("GTO 1\n")) return;
    s.WriteAll("nak", 3, 1.0);
    s.ReadSome(buf, sizeof(buf), 1.0);
  });
  RobotiqUrcapLink link(Config(fake.port()));
  link.Connect();
  RobotiqGripperRequest r;
  EXPECT_TRUE(link.WriteRequest(r)) << link.failure_reason();
  RobotiqGripperStatus out;
  EXPECT_TRUE(link.ReadStatus(out)) << link.failure_reason();  // the newline after ack is skipped
  EXPECT_EQ(out.g_sta, 3);
  EXPECT_FALSE(link.WriteRequest(r));
  EXPECT_EQ(std::string(link.failure_reason()),
            "gripper urcap 127.0.0.1:" + std::to_string(fake.port()) + ": write request: expected 'ack', got 'nak'");
  link.Disconnect();
  peer.join();
}

TEST(RobotiqUrcapLinkTest, UseBeforeConnect) {
  RobotiqUrcapLink link(Config(1));
  RobotiqGripperStatus out;
  EXPECT_FALSE(link.ReadStatus(out));
  EXPECT_STREQ(link.failure_reason(), "gripper urcap 127.0.0.1:1: not connected");
}

}  // namespace
}  // namespace slip::hw

// The dashboard, client and server: UrDashboardClient against UrSimServer, and the server's exact reply
// strings read with a plain socket.
#include "engine/hardware/ur/ur_dashboard_client.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "engine/hardware/net/tcp_listener.h"
#include "engine/hardware/ur/ur_dashboard_protocol.h"
#include "engine/hardware/ur/ur_sim_server.h"

namespace slip::hw {
namespace {

class DashboardTest : public ::testing::Test {
 protected:
  void Start(double unlock_delay_s) {
    UrSimServerConfig c;
    c.rtde_port = c.primary_port = c.secondary_port = c.dashboard_port = 0;
    c.protective_stop_unlock_delay_s = unlock_delay_s;
    c.log = [](const std::string&) {};
    server_ = std::make_unique<UrSimServer>(c);
    server_->Start();
    client_.Connect("127.0.0.1", server_->dashboard_port(), 2.0);
  }
  void SetUp() override { Start(0.0); }

  std::unique_ptr<UrSimServer> server_;
  UrDashboardClient client_;
};

TEST_F(DashboardTest, ExactReplies) {
  EXPECT_EQ(client_.Command("robotmode"), "Robotmode: POWER_OFF");
  EXPECT_EQ(client_.Command("safetymode"), "Safetymode: NORMAL");
  EXPECT_EQ(client_.Command("power on"), "Powering on");
  EXPECT_EQ(client_.Command("robotmode"), "Robotmode: IDLE");
  EXPECT_EQ(client_.Command("brake release"), "Brake releasing");
  EXPECT_EQ(client_.Command("robotmode"), "Robotmode: RUNNING");
  EXPECT_EQ(client_.Command("running"), "Program running: false");
  EXPECT_EQ(client_.Command("play"), "Failed to execute: play");  // nothing loaded
  EXPECT_EQ(client_.Command("stop"), "Failed to execute: stop");
  EXPECT_EQ(client_.Command("programState"), "STOPPED <unnamed>");
  EXPECT_EQ(client_.Command("close popup"), "closing popup");
  EXPECT_EQ(client_.Command("close safety popup"), "closing safety popup");
  EXPECT_EQ(client_.Command("get robot model"), "UR5");
  EXPECT_EQ(client_.Command("PolyscopeVersion").rfind("URSoftware 3.15.8.106339", 0), 0u);
  EXPECT_EQ(client_.Command("make coffee"), "could not understand: 'make coffee'");
  EXPECT_EQ(client_.Command("power off"), "Powering off");
  EXPECT_EQ(client_.Command("robotmode"), "Robotmode: POWER_OFF");
  EXPECT_EQ(server_->counters().dashboard_commands, 17u);
}

TEST_F(DashboardTest, TypedCallsFollowTheModes) {
  EXPECT_EQ(client_.RobotMode(), UrRobotMode::kPowerOff);
  client_.PowerOn();
  client_.BrakeRelease();
  EXPECT_EQ(client_.RobotMode(), UrRobotMode::kRunning);
  EXPECT_EQ(server_->status().robot_mode, UrRobotMode::kRunning);
  EXPECT_EQ(client_.SafetyMode(), UrSafetyMode::kNormal);
  EXPECT_FALSE(client_.ProgramRunning());
  client_.CloseSafetyPopup();
  try {
    client_.Play();
    FAIL();
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("'play' answered 'Failed to execute: play'"), std::string::npos) << e.what();
  }
}

TEST_F(DashboardTest, ProtectiveStopIsShownAndUnlocked) {
  server_->TriggerProtectiveStop();
  EXPECT_EQ(client_.Command("safetymode"), "Safetymode: PROTECTIVE_STOP");
  EXPECT_EQ(client_.SafetyMode(), UrSafetyMode::kProtectiveStop);
  client_.UnlockProtectiveStop();
  EXPECT_EQ(client_.SafetyMode(), UrSafetyMode::kNormal);
}

TEST(DashboardDelayTest, UnlockWithinFiveSecondsIsRefusedWithTheControllersWords) {
  UrSimServerConfig c;
  c.rtde_port = c.primary_port = c.secondary_port = c.dashboard_port = 0;
  c.log = [](const std::string&) {};
  UrSimServer server(c);
  server.Start();
  UrDashboardClient client;
  client.Connect("127.0.0.1", server.dashboard_port(), 2.0);
  server.TriggerProtectiveStop();
  EXPECT_EQ(client.Command("unlock protective stop"),
            "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of protective stop "
            "before unlocking");
  EXPECT_THROW(client.UnlockProtectiveStop(), HardwareError);
  EXPECT_EQ(server.status().safety_mode, UrSafetyMode::kProtectiveStop);
}

TEST(DashboardWireTest, WelcomeLineAndQuitClose) {
  UrSimServerConfig c;
  c.rtde_port = c.primary_port = c.secondary_port = c.dashboard_port = 0;
  c.log = [](const std::string&) {};
  UrSimServer server(c);
  server.Start();
  TcpStream s = TcpStream::Connect("127.0.0.1", server.dashboard_port(), 3.0);
  std::string got;
  char buf[256];
  const auto read_line = [&] {
    while (got.find('\n') == std::string::npos) {
      const auto n = s.ReadSome(buf, sizeof(buf), 1.0);
      if (n <= 0) return std::string("<closed>");
      got.append(buf, static_cast<std::size_t>(n));
    }
    const std::string line = got.substr(0, got.find('\n'));
    got.erase(0, got.find('\n') + 1);
    return line;
  };
  EXPECT_EQ(read_line(), "Connected: Universal Robots Dashboard Server");
  ASSERT_TRUE(s.WriteAll("robotmode\r\nsafetymode\n", 22, 1.0));  // CRLF too; two in one write
  EXPECT_EQ(read_line(), "Robotmode: POWER_OFF");
  EXPECT_EQ(read_line(), "Safetymode: NORMAL");
  ASSERT_TRUE(s.WriteAll("quit\n", 5, 1.0));
  EXPECT_EQ(read_line(), "Disconnected");
  EXPECT_EQ(read_line(), "<closed>");
}

TEST(DashboardClientTest, AServerThatIsNotADashboardIsRefused) {
  TcpListener l = TcpListener::Bind("127.0.0.1", 0);
  std::thread peer([&] {
    TcpStream s;
    if (l.Accept(s, 3.0)) s.WriteAll("hello\n", 6, 1.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  });
  UrDashboardClient client;
  try {
    client.Connect("127.0.0.1", l.port(), 3.0);
    ADD_FAILURE();
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("not a UR dashboard server (it greeted with 'hello')"), std::string::npos)
        << e.what();
  }
  peer.join();
}

TEST(DashboardClientTest, ASilentServerTimesOut) {
  TcpListener l = TcpListener::Bind("127.0.0.1", 0);
  UrDashboardClient client;
  EXPECT_THROW(client.Connect("127.0.0.1", l.port(), 0.1), HardwareError);
}

TEST(DashboardProtocolTest, ModeNamesRoundTrip) {
  for (int m = -1; m <= 8; ++m) {
    const auto mode = static_cast<UrRobotMode>(m);
    EXPECT_EQ(dashboard::ParseRobotModeName(dashboard::RobotModeName(mode)), mode);
  }
  for (int m = 1; m <= 13; ++m) {
    const auto mode = static_cast<UrSafetyMode>(m);
    EXPECT_EQ(dashboard::ParseSafetyModeName(dashboard::SafetyModeName(mode)), mode);
  }
  EXPECT_FALSE(dashboard::ParseRobotModeName("running"));
}

}  // namespace
}  // namespace slip::hw

// RobotiqModbusLink (libmodbus) against RobotiqModbusServer (own RTU framing) over a pseudo-terminal.
#include "engine/hardware/robotiq/robotiq_modbus_link.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/robotiq/robotiq_modbus_server.h"

namespace slip::hw {
namespace {

RobotiqGripperStatus Active() {
  RobotiqGripperStatus s;
  s.g_act = 1;
  s.g_sta = 3;
  return s;
}

// Plays the gripper's activation: once a client sets rACT, gSTA goes to 3.
class Activator {
 public:
  explicit Activator(GripperRegisterBank& bank) : thread_([this, &bank] {
      while (!stop_) {
        if (bank.Request().r_act == 1) {
          bank.SetStatus(Active());
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }) {}
  ~Activator() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

RobotiqModbusLinkConfig Config(const std::string& device) {
  RobotiqModbusLinkConfig c;
  c.device = device;
  c.response_timeout_s = 0.2;
  c.activation_timeout_s = 2.0;
  return c;
}

std::string ConnectError(RobotiqModbusLink& link) {
  try {
    link.Connect();
  } catch (const HardwareError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotiqModbusLinkTest, ActivatesThenWritesAndReads) {
  GripperRegisterBank bank;
  RobotiqModbusServer server(bank);
  Activator activator(bank);
  RobotiqModbusLink link(Config(server.device_path()));
  link.Connect();
  EXPECT_EQ(bank.request_writes(), 2u);  // rACT cleared, then set

  RobotiqGripperRequest r;
  r.r_pr = 200;
  r.r_sp = 10;
  r.r_fr = 30;
  ASSERT_TRUE(link.WriteRequest(r)) << link.failure_reason();
  const RobotiqGripperRequest got = bank.Request();
  EXPECT_EQ(got.r_act, 1);
  EXPECT_EQ(got.r_gto, 1);
  EXPECT_EQ(got.r_pr, 200);
  EXPECT_EQ(got.r_sp, 10);
  EXPECT_EQ(got.r_fr, 30);

  RobotiqGripperStatus s = Active();
  s.g_gto = 1;
  s.g_obj = 2;
  s.g_pr = 200;
  s.g_po = 187;
  s.g_flt = 0;
  bank.SetStatus(s);
  RobotiqGripperStatus out;
  ASSERT_TRUE(link.ReadStatus(out)) << link.failure_reason();
  EXPECT_EQ(out.g_obj, 2);
  EXPECT_EQ(out.g_po, 187);
  EXPECT_EQ(out.g_pr, 200);
  EXPECT_EQ(out.g_sta, 3);
  EXPECT_EQ(server.counters().exceptions, 0u);
  EXPECT_EQ(server.counters().bad_frames, 0u);
  EXPECT_GE(server.counters().requests, 5u);
}

TEST(RobotiqModbusLinkTest, AnActiveGripperIsNotReactivated) {
  GripperRegisterBank bank;
  bank.SetStatus(Active());
  RobotiqModbusServer server(bank);
  RobotiqModbusLink link(Config(server.device_path()));
  link.Connect();
  EXPECT_EQ(bank.request_writes(), 0u);
}

TEST(RobotiqModbusLinkTest, DeviceGoneIsFalseWithOneLineReasonAndStaysFailed) {
  GripperRegisterBank bank;
  bank.SetStatus(Active());
  RobotiqModbusServer server(bank);
  RobotiqModbusLink link(Config(server.device_path()));
  link.Connect();
  server.Stop();
  RobotiqGripperStatus out;
  EXPECT_FALSE(link.ReadStatus(out));
  const std::string reason = link.failure_reason();
  EXPECT_EQ(reason.rfind("gripper modbus " + server.device_path() + ": read status (FC04 at 0x07D0): ", 0), 0u) << reason;
  EXPECT_EQ(reason.find('\n'), std::string::npos);
  EXPECT_FALSE(link.WriteRequest(RobotiqGripperRequest{}));
  EXPECT_EQ(std::string(link.failure_reason()), reason);
}

TEST(RobotiqModbusLinkTest, WrongSlaveIdTimesOutWithAHint) {
  GripperRegisterBank bank;
  RobotiqModbusServer server(bank);
  RobotiqModbusLinkConfig c = Config(server.device_path());
  c.slave_id = 5;
  c.response_timeout_s = 0.05;
  RobotiqModbusLink link(c);
  const std::string msg = ConnectError(link);
  EXPECT_NE(msg.find("read status (FC04 at 0x07D0): Connection timed out (no reply from slave 5"), std::string::npos) << msg;
  EXPECT_EQ(server.counters().other_slave, 2u);  // the request and its retry
}

TEST(RobotiqModbusLinkTest, ActivationThatNeverCompletesTimesOut) {
  GripperRegisterBank bank;
  RobotiqModbusServer server(bank);
  RobotiqModbusLinkConfig c = Config(server.device_path());
  c.activation_timeout_s = 0.2;
  RobotiqModbusLink link(c);
  EXPECT_EQ(ConnectError(link), "gripper modbus " + server.device_path() +
                                    ": activation did not complete within 0.2 s (gSTA 0, gFLT 0x00)");
}

TEST(RobotiqModbusLinkTest, MissingDeviceAndUseBeforeConnect) {
  RobotiqModbusLink link(Config("/dev/no-such-gripper"));
  RobotiqGripperStatus out;
  EXPECT_FALSE(link.ReadStatus(out));
  EXPECT_STREQ(link.failure_reason(), "gripper modbus /dev/no-such-gripper: not connected");
  EXPECT_EQ(ConnectError(link), "gripper modbus /dev/no-such-gripper: open: No such file or directory");
}

}  // namespace
}  // namespace slip::hw

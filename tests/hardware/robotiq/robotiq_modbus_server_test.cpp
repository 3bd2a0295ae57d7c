// RobotiqModbusServer over its pseudo-terminal: bytes by hand, then a link.
#include "engine/hardware/robotiq/robotiq_modbus_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/robotiq/modbus_rtu_frame.h"
#include "engine/hardware/robotiq/robotiq_modbus_link.h"
#include "engine/hardware/serial/serial_port.h"

namespace slip::hw {
namespace {

RobotiqGripperStatus Active() {
  RobotiqGripperStatus s;
  s.g_act = 1;
  s.g_sta = 3;
  return s;
}

TEST(RobotiqModbusServerTest, SurvivesGarbageOnTheLine) {
  GripperRegisterBank bank;
  bank.SetStatus(Active());
  RobotiqModbusServer server(bank);
  {
    SerialPort noise;
    noise.Open(server.device_path());
    // a corrupted close request, then bytes of no function at all
    const std::uint8_t bad[] = {0x09, 0x10, 0x03, 0xE8, 0x00, 0x03, 0x06, 0x09, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0x42, 0x28,
                                0xFF, 0x00, 0x55, 0xAA, 0x13, 0x37};
    ASSERT_TRUE(noise.Write(bad, sizeof(bad), 1.0));
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (server.counters().bad_frames < sizeof(bad) && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  EXPECT_EQ(server.counters().bad_frames, 21u);  // every byte dropped, nothing answered
  EXPECT_EQ(server.counters().requests, 0u);
  EXPECT_EQ(bank.request_writes(), 0u);
  RobotiqModbusLinkConfig c;
  c.device = server.device_path();
  RobotiqModbusLink link(c);
  link.Connect();
  RobotiqGripperStatus out;
  EXPECT_TRUE(link.ReadStatus(out)) << link.failure_reason();
}

TEST(RobotiqModbusServerTest, AnswersTheManualsStatusRequestOnThePty) {
  GripperRegisterBank bank;
  RobotiqGripperStatus s = Active();
  s.g_gto = 1;
  s.g_obj = 2;
  s.g_pr = 0xFF;
  s.g_po = 0xBD;
  bank.SetStatus(s);
  RobotiqModbusServer server(bank);
  SerialPort port;
  port.Open(server.device_path());
  const std::uint8_t fc04[] = {0x09, 0x04, 0x07, 0xD0, 0x00, 0x03, 0xB1, 0xCE};
  ASSERT_TRUE(port.Write(fc04, sizeof(fc04), 1.0));
  std::uint8_t got[32];
  std::size_t n = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (n < 11 && std::chrono::steady_clock::now() < end) {
    const long r = port.Read(got + n, sizeof(got) - n, 0.05);
    ASSERT_GE(r, 0);
    n += static_cast<std::size_t>(r);
  }
  const std::uint8_t grasped[] = {0x09, 0x04, 0x06, 0xB9, 0x00, 0x00, 0xFF, 0xBD, 0x00, 0x5C, 0x9A};
  ASSERT_EQ(n, sizeof(grasped));
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(got[i], grasped[i]) << i;
  EXPECT_EQ(server.counters().requests, 1u);
  EXPECT_EQ(bank.status_reads(), 1u);
}

}  // namespace
}  // namespace slip::hw

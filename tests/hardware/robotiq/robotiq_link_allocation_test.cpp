// After Connect the gripper links allocate nothing: WriteRequest and ReadStatus over Modbus RTU
// (libmodbus) and over the URCap socket, with the servers' threads answering them (every heap call
// of the process counts).
#include <gtest/gtest.h>

#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/robotiq/robotiq_modbus_link.h"
#include "engine/hardware/robotiq/robotiq_modbus_server.h"
#include "engine/hardware/robotiq/robotiq_urcap_link.h"
#include "engine/hardware/robotiq/robotiq_urcap_server.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/heap_call_counter.h"

namespace slip::hw {
namespace {

TEST(RobotiqLinkAllocationTest, ModbusWriteAndReadAllocateNothing) {
  GripperRegisterBank bank;
  RobotiqGripperStatus active;
  active.g_act = 1;
  active.g_sta = 3;
  bank.SetStatus(active);
  RobotiqModbusServer server(bank);
  RobotiqModbusLinkConfig c;
  c.device = server.device_path();
  RobotiqModbusLink link(c);
  link.Connect();
  RobotiqGripperRequest r;
  RobotiqGripperStatus s;
  ASSERT_TRUE(link.WriteRequest(r));
  ASSERT_TRUE(link.ReadStatus(s));
  const long news = testing_support::Allocations();
  const long heap = testing_support::HeapCalls();
  for (int i = 0; i < 100; ++i) {
    r.r_pr = static_cast<std::uint8_t>(i);
    ASSERT_TRUE(link.WriteRequest(r)) << link.failure_reason();
    ASSERT_TRUE(link.ReadStatus(s)) << link.failure_reason();
  }
  EXPECT_EQ(testing_support::Allocations() - news, 0);
  EXPECT_EQ(testing_support::HeapCalls() - heap, 0);
  EXPECT_EQ(bank.Request().r_pr, 99);
}

TEST(RobotiqLinkAllocationTest, UrcapWriteAndReadAllocateNothing) {
  GripperRegisterBank bank;
  RobotiqGripperStatus active;
  active.g_act = 1;
  active.g_sta = 3;
  bank.SetStatus(active);
  RobotiqUrcapServerConfig sc;
  sc.port = 0;
  RobotiqUrcapServer server(bank, sc);
  RobotiqUrcapLinkConfig c;
  c.port = server.port();
  RobotiqUrcapLink link(c);
  link.Connect();
  RobotiqGripperRequest r;
  RobotiqGripperStatus s;
  ASSERT_TRUE(link.WriteRequest(r));
  ASSERT_TRUE(link.ReadStatus(s));
  const long news = testing_support::Allocations();
  const long heap = testing_support::HeapCalls();
  for (int i = 0; i < 100; ++i) {
    r.r_pr = static_cast<std::uint8_t>(i);
    ASSERT_TRUE(link.WriteRequest(r)) << link.failure_reason();
    ASSERT_TRUE(link.ReadStatus(s)) << link.failure_reason();
  }
  EXPECT_EQ(testing_support::Allocations() - news, 0);
  EXPECT_EQ(testing_support::HeapCalls() - heap, 0);
  EXPECT_EQ(bank.Request().r_pr, 99);
}

}  // namespace
}  // namespace slip::hw

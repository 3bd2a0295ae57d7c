// The Modbus RTU server checked against an independent implementation: Debian's python3-pymodbus
// as the master, over the server's pseudo-terminal.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <sys/wait.h>

#include "engine/hardware/robotiq/gripper_register_bank.h"
#include "engine/hardware/robotiq/robotiq_modbus_server.h"

#ifndef SLIP_PYMODBUS_CLIENT_SCRIPT
#error "SLIP_PYMODBUS_CLIENT_SCRIPT must name tests/hardware/robotiq/pymodbus_client_check.py"
#endif

namespace slip::hw {
namespace {

// Runs `command`, returns its exit status and (in `out`) what it printed on stdout and stderr.
int RunCommand(const std::string& command, std::string& out) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return -1;
  char buf[256];
  while (std::fgets(buf, sizeof(buf), p) != nullptr) out += buf;
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RobotiqModbusPymodbusTest, PymodbusReadsStatusAndWritesARequest) {
  GripperRegisterBank bank;
  RobotiqGripperStatus s;
  s.g_act = 1;
  s.g_gto = 1;
  s.g_sta = 3;
  s.g_obj = 2;
  s.g_pr = 0xFF;
  s.g_po = 0xBD;
  bank.SetStatus(s, 0x12);
  RobotiqModbusServer server(bank);
  std::string out;
  const int rc = RunCommand("timeout 30 /usr/bin/python3 " SLIP_PYMODBUS_CLIENT_SCRIPT " " + server.device_path(), out);
  ASSERT_EQ(rc, 0) << out;
  // status B9 00 | 00 FF | BD 12, read by FC04 and by FC03
  EXPECT_NE(out.find("fc04 B900 00FF BD12\n"), std::string::npos) << out;
  EXPECT_NE(out.find("fc03 B900 00FF BD12\n"), std::string::npos) << out;
  EXPECT_NE(out.find("fc16 03E8 3\n"), std::string::npos) << out;
  EXPECT_NE(out.find("exception 2\n"), std::string::npos) << out;
  const RobotiqGripperRequest r = bank.Request();
  EXPECT_EQ(r.r_act, 1);
  EXPECT_EQ(r.r_gto, 1);
  EXPECT_EQ(r.r_pr, 200);
  EXPECT_EQ(r.r_sp, 10);
  EXPECT_EQ(r.r_fr, 30);
  EXPECT_EQ(bank.request_writes(), 1u);
  EXPECT_EQ(server.counters().requests, 4u);
  EXPECT_EQ(server.counters().exceptions, 1u);
  EXPECT_EQ(server.counters().bad_frames, 0u);
}

}  // namespace
}  // namespace slip::hw

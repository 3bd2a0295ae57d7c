// An independent implementation against UrSimServer: a Python RTDE client written from UR's protocol
// (rtde_python_client.py, standard library only) handshakes, sets up recipes, reads state and writes
// input registers.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <string>
#include <thread>

#include "engine/hardware/ur/ur_sim_server.h"
#include "slip_build_info.h"

namespace slip::hw {
namespace {

TEST(RtdePythonClientTest, UrsOwnProtocolFromPython) {
  UrSimServerConfig c;
  c.rtde_port = c.primary_port = c.secondary_port = c.dashboard_port = 0;
  c.log = [](const std::string&) {};
  UrSimServer server(c);
  server.Start();
  std::atomic<bool> stop{false};
  std::thread loop([&] {
    UrArmState s;
    s.actual_q = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    while (!stop) {
      s.timestamp += 0.008;
      server.PublishState(s);
      std::this_thread::sleep_for(std::chrono::milliseconds(8));
    }
  });
  const std::string command = std::string("python3 ") + SLIP_SOURCE_DIR +
                              "/tests/hardware/ur/rtde_python_client.py " + std::to_string(server.rtde_port()) +
                              " 2>&1";
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buf[512];
  while (std::fgets(buf, sizeof(buf), pipe)) output += buf;
  const int status = ::pclose(pipe);
  stop = true;
  loop.join();
  EXPECT_EQ(status, 0) << output;
  EXPECT_EQ(output, "ok\n");
  EXPECT_GE(server.counters().rtde_inputs_received, 1u);
}

}  // namespace
}  // namespace slip::hw

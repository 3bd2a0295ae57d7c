// RobotiqModbusLink (libmodbus) against an independent slave: Debian's python3-pymodbus serving
// one end of a pseudo-terminal pair that socat makes, the link on the other end.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "engine/hardware/robotiq/robotiq_modbus_link.h"

#ifndef SLIP_PYMODBUS_SERVER_SCRIPT
#error "SLIP_PYMODBUS_SERVER_SCRIPT must name tests/hardware/robotiq/pymodbus_server_check.py"
#endif

extern char** environ;

namespace slip::hw {
namespace {

// A child process, ended (SIGTERM) and reaped when it goes out of scope.
class Child {
 public:
  Child(std::vector<std::string> argv, const std::string& stdout_path) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!stdout_path.empty()) {
      posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    }
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool WaitFor(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

TEST(RobotiqModbusLinkPymodbusTest, LinkReadsAndWritesAPymodbusSlave) {
  char dir_template[] = "/tmp/slip_modbus_pair_XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  const std::string dir = dir_template;
  const std::string a = dir + "/slave", b = dir + "/master", log = dir + "/pymodbus.log";
  {
    Child socat({"/usr/bin/socat", "pty,raw,echo=0,link=" + a, "pty,raw,echo=0,link=" + b}, "");
    ASSERT_TRUE(socat.started());
    struct stat st{};
    ASSERT_TRUE(WaitFor([&] { return stat(a.c_str(), &st) == 0 && stat(b.c_str(), &st) == 0; }, 5.0));
    Child slave({"/usr/bin/python3", SLIP_PYMODBUS_SERVER_SCRIPT, a}, log);
    ASSERT_TRUE(slave.started());
    ASSERT_TRUE(WaitFor([&] { return ReadFile(log).find("serving") != std::string::npos; }, 10.0)) << ReadFile(log);

    RobotiqModbusLinkConfig c;
    c.device = b;
    c.response_timeout_s = 0.5;
    RobotiqModbusLink link(c);
    // the slave opens its end a moment after saying so: the first tries may go unanswered
    std::string last_error;
    const bool connected = WaitFor(
        [&] {
          try {
            link.Connect();
            return true;
          } catch (const HardwareError& e) {
            last_error = e.what();
            return false;
          }
        },
        10.0);
    ASSERT_TRUE(connected) << last_error << "\n" << ReadFile(log);

    RobotiqGripperStatus s;
    ASSERT_TRUE(link.ReadStatus(s)) << link.failure_reason();
    EXPECT_EQ(s.g_act, 1);
    EXPECT_EQ(s.g_gto, 1);
    EXPECT_EQ(s.g_sta, 3);
    EXPECT_EQ(s.g_obj, 2);
    EXPECT_EQ(s.g_pr, 0xFF);
    EXPECT_EQ(s.g_po, 0xBD);
    RobotiqGripperRequest r;
    r.r_pr = 200;
    r.r_sp = 10;
    r.r_fr = 30;
    ASSERT_TRUE(link.WriteRequest(r)) << link.failure_reason();
    // 0x0900 (rACT, rGTO), 0x00C8 (rPR 200), 0x0A1E (rSP 10, rFR 30) at 1000
    EXPECT_TRUE(WaitFor([&] { return ReadFile(log).find("write 1000 2304 200 2590\n") != std::string::npos; }, 5.0))
        << ReadFile(log);
    EXPECT_EQ(ReadFile(log).find("write 1000 0"), std::string::npos) << "an active gripper was re-activated";
    link.Disconnect();
  }
  std::remove(log.c_str());
  rmdir(dir.c_str());
}

}  // namespace
}  // namespace slip::hw

// UrArmLink against UrSimServer on 127.0.0.1: the whole UR side of the bridge, client and server.
#include "engine/hardware/ur/ur_arm_link.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "engine/hardware/ur/ur_script_sender.h"
#include "engine/hardware/ur/ur_sim_server.h"
#include "tests/support/allocation_counter.h"

namespace slip::hw {
namespace {

// The simulation loop of `slipsim serve`, reduced to an arm that reaches each servoj target at once.
class SimLoop {
 public:
  explicit SimLoop(UrSimServer& server) : server_(server) {
    thread_ = std::thread([this] { Run(); });
  }
  ~SimLoop() { Halt(); }
  void Halt() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void Pause(bool paused) { paused_ = paused; }
  /// Stops recording steps (so that the loop itself does not allocate).
  void Record(bool record) { record_ = record; }
  std::vector<UrProgramStep> steps() {
    std::lock_guard<std::mutex> lock(mutex_);
    return steps_;
  }
  std::array<double, 6> q() {
    std::lock_guard<std::mutex> lock(mutex_);
    return state_.actual_q;
  }

 private:
  void Run() {
    while (!stop_) {
      if (paused_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      server_.WaitForInputs(0.02);
      const UrProgramStep step = server_.StepProgram();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (step.motion == UrMotion::kServoJ) {
          state_.target_q = step.q;
          state_.actual_q = step.q;
        }
        state_.timestamp += 0.008;
        state_.speed_scaling = 1.0;
        if (record_) steps_.push_back(step);
      }
      server_.PublishState(state_);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  UrSimServer& server_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> paused_{false};
  std::atomic<bool> record_{true};
  std::mutex mutex_;
  UrArmState state_;
  std::vector<UrProgramStep> steps_;
};

class UrArmLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    UrSimServerConfig c;
    c.rtde_port = c.primary_port = c.secondary_port = c.dashboard_port = 0;
    c.protective_stop_unlock_delay_s = 0.0;
    c.log = [this](const std::string& line) {
      std::lock_guard<std::mutex> lock(log_mutex_);
      server_log_.push_back(line);
    };
    server_ = std::make_unique<UrSimServer>(c);
    server_->Start();
    loop_ = std::make_unique<SimLoop>(*server_);
  }
  void TearDown() override {
    loop_.reset();
    server_->Stop();
  }

  UrArmLinkConfig LinkConfig(bool motion) const {
    UrArmLinkConfig c;
    c.host = "127.0.0.1";
    c.rtde_port = server_->rtde_port();
    c.script_port = server_->secondary_port();
    c.dashboard_port = server_->dashboard_port();
    c.allow_motion = motion;
    c.log = [](const char*) {};
    return c;
  }

  bool ServerLogHas(const std::string& text) {
    std::lock_guard<std::mutex> lock(log_mutex_);
    for (const std::string& line : server_log_) {
      if (line.find(text) != std::string::npos) return true;
    }
    return false;
  }

  std::unique_ptr<UrSimServer> server_;
  std::unique_ptr<SimLoop> loop_;
  std::mutex log_mutex_;
  std::vector<std::string> server_log_;
};

TEST_F(UrArmLinkTest, FrequencyIsTheRateTheControllerSendsAtNotTheRateAskedFor) {
  // a CB3 (125 Hz) sends every floor(125 / f)-th cycle: asked for 100 Hz it sends every cycle
  for (const auto& [asked, sent] : {std::pair{100.0, 125.0}, std::pair{62.5, 62.5}, std::pair{50.0, 62.5},
                                    std::pair{0.0, 125.0}}) {
    UrArmLinkConfig c = LinkConfig(false);
    c.frequency_hz = asked;
    UrArmLink link(c);
    link.Connect();
    EXPECT_DOUBLE_EQ(link.frequency_hz(), sent) << "asked for " << asked << " Hz";
    link.Disconnect();
  }
}

TEST_F(UrArmLinkTest, DryRunReadsStateAndSendsNoMotion) {
  UrArmLink link(LinkConfig(false));
  link.Connect();
  EXPECT_EQ(link.protocol_version(), 2);
  EXPECT_EQ(link.controller_version(), "3.15.8.106339");
  EXPECT_DOUBLE_EQ(link.frequency_hz(), 125.0);
  UrArmState s;
  double last = 0.0;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(link.WaitState(s, 1.0)) << link.failure_reason();
    EXPECT_GT(s.timestamp, last);
    last = s.timestamp;
    ASSERT_TRUE(link.SendMotion(UrMotion::kServoJ, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  }
  EXPECT_GE(s.timestamp, 42.0);  // the controller "booted" 42 s before the simulation
  EXPECT_EQ(s.robot_mode, static_cast<int>(UrRobotMode::kPowerOff));
  EXPECT_EQ(link.motion_commands_sent(), 10u);
  const UrSimServerCounters c = server_->counters();
  EXPECT_EQ(c.motion_commands_executed, 0u);
  EXPECT_EQ(c.programs_accepted, 0u);
  EXPECT_EQ(c.rtde_inputs_received, 0u);
  EXPECT_EQ(server_->status().robot_mode, UrRobotMode::kPowerOff);  // a dry run never powers on
  EXPECT_EQ(loop_->q()[0], 0.0);
}

TEST_F(UrArmLinkTest, MotionPowersOnUploadsTheProgramAndServos) {
  UrArmLink link(LinkConfig(true));
  link.Connect();
  EXPECT_EQ(server_->status().robot_mode, UrRobotMode::kRunning);
  EXPECT_TRUE(server_->status().program_running);
  EXPECT_EQ(server_->counters().programs_accepted, 1u);
  UrArmState s;
  std::array<double, 6> q{0.0, -1.5, 1.2, -1.0, 0.1, 0.0};
  for (int i = 0; i < 30; ++i) {
    ASSERT_TRUE(link.WaitState(s, 1.0)) << link.failure_reason();
    EXPECT_EQ(s.program_state, static_cast<int>(UrProgramState::kRunning));
    EXPECT_EQ(s.runtime_state, 2u);
    q[5] = 0.01 * i;
    ASSERT_TRUE(link.SendMotion(UrMotion::kServoJ, q)) << link.failure_reason();
  }
  // hold keeps servoing to the last target; the state shows it within a few cycles
  for (int i = 0; i < 100 && s.actual_q[5] != q[5]; ++i) {
    ASSERT_TRUE(link.WaitState(s, 1.0)) << link.failure_reason();
    ASSERT_TRUE(link.SendMotion(UrMotion::kHold, q));
  }
  EXPECT_DOUBLE_EQ(s.actual_q[1], -1.5);
  EXPECT_NEAR(s.actual_q[5], 0.29, 1e-12);
  bool saw_params = false;
  for (const UrProgramStep& step : loop_->steps()) {
    if (step.motion == UrMotion::kServoJ) {
      saw_params = step.servoj_time_s == 0.008 && step.lookahead_time_s == 0.1 && step.gain == 300.0;
    }
  }
  EXPECT_TRUE(saw_params);
  EXPECT_GE(server_->counters().motion_commands_executed, 30u);
  EXPECT_EQ(link.motion_commands_sent(), 30u);
}

TEST_F(UrArmLinkTest, ServojTimeIsTheControllersControlPeriod) {
  // servoj t left 0: an e-Series (500 Hz) gets 2 ms, the period its targets come at
  loop_.reset();
  server_->Stop();
  UrSimServerConfig e;
  e.rtde_port = e.primary_port = e.secondary_port = e.dashboard_port = 0;
  e.frequency_hz = 500.0;
  e.version = UrControllerVersion{5, 11, 8, 112059};
  e.log = [](const std::string&) {};
  server_ = std::make_unique<UrSimServer>(e);
  server_->Start();
  loop_ = std::make_unique<SimLoop>(*server_);
  UrArmLinkConfig c = LinkConfig(true);
  c.frequency_hz = 0.0;
  UrArmLink link(c);
  link.Connect();
  EXPECT_DOUBLE_EQ(link.frequency_hz(), 500.0);
  UrArmState s;
  const std::array<double, 6> q{0.0, -1.5, 1.2, -1.0, 0.1, 0.0};
  for (int i = 0; i < 100 && server_->counters().motion_commands_executed == 0; ++i) {
    ASSERT_TRUE(link.WaitState(s, 1.0)) << link.failure_reason();
    ASSERT_TRUE(link.SendMotion(UrMotion::kServoJ, q)) << link.failure_reason();
  }
  double t = 0.0;
  for (const UrProgramStep& step : loop_->steps()) {
    if (step.motion == UrMotion::kServoJ) t = step.servoj_time_s;
  }
  EXPECT_DOUBLE_EQ(t, 0.002);
}

TEST_F(UrArmLinkTest, TheSteadyPathDoesNotAllocate) {
  UrArmLink link(LinkConfig(true));
  link.Connect();
  loop_->Record(false);
  UrArmState s;
  std::array<double, 6> q{0.0, -1.5, 1.2, -1.0, 0.1, 0.0};
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(link.WaitState(s, 1.0)) << link.failure_reason();
    ASSERT_TRUE(link.SendMotion(UrMotion::kServoJ, q));
  }
  const long before = testing_support::Allocations();
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(link.WaitState(s, 1.0));
    q[0] = 0.001 * i;
    ASSERT_TRUE(link.SendMotion(i % 50 == 49 ? UrMotion::kHold : UrMotion::kServoJ, q));
  }
  // counts every thread: the link, and the server and its loop too
  EXPECT_EQ(testing_support::Allocations() - before, 0);
}

TEST_F(UrArmLinkTest, StopCommandReachesTheProgram) {
  UrArmLink link(LinkConfig(true));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  ASSERT_TRUE(link.SendMotion(UrMotion::kStop, {}));
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(link.WaitState(s, 1.0)) << link.failure_reason();
    ASSERT_TRUE(link.SendMotion(UrMotion::kStop, {}));
  }
  bool stopped = false;
  for (const UrProgramStep& step : loop_->steps()) stopped = stopped || step.motion == UrMotion::kStop;
  EXPECT_TRUE(stopped);
}

TEST_F(UrArmLinkTest, TheWatchdogStopsTheArmWhenTheCounterStops) {
  UrArmLink link(LinkConfig(true));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  ASSERT_TRUE(link.SendMotion(UrMotion::kServoJ, {0.1, 0, 0, 0, 0, 0}));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (server_->counters().watchdog_stops == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(server_->counters().watchdog_stops, 1u);
  EXPECT_TRUE(ServerLogHas("watchdog stop"));
  bool failed = false;
  for (int i = 0; i < 200 && !failed; ++i) failed = !link.WaitState(s, 1.0);
  EXPECT_TRUE(failed);
  EXPECT_NE(std::string(link.failure_reason()).find("watchdog"), std::string::npos) << link.failure_reason();
  EXPECT_FALSE(link.SendMotion(UrMotion::kServoJ, {}));  // a failed link stays failed
  const auto steps = loop_->steps();
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.back().motion, UrMotion::kStop);
  EXPECT_EQ(steps.back().state, UrProgramState::kWatchdogStop);
}

TEST_F(UrArmLinkTest, AProtectiveStopEndsTheLinkWithTheRobotsWords) {
  UrArmLink link(LinkConfig(true));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  server_->TriggerProtectiveStop();
  bool failed = false;
  for (int i = 0; i < 50 && !failed; ++i) {
    failed = !link.WaitState(s, 1.0);
    if (!failed) link.SendMotion(UrMotion::kHold, {});
  }
  ASSERT_TRUE(failed);
  EXPECT_NE(std::string(link.failure_reason()).find("protective stop (safety mode PROTECTIVE_STOP)"),
            std::string::npos)
      << link.failure_reason();
  EXPECT_EQ(loop_->steps().back().motion, UrMotion::kStop);
}

TEST_F(UrArmLinkTest, ConnectRefusesAProtectivelyStoppedRobot) {
  server_->SetSafetyMode(UrSafetyMode::kProtectiveStop);
  UrArmLink link(LinkConfig(true));
  try {
    link.Connect();
    FAIL();
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("safety mode PROTECTIVE_STOP"), std::string::npos) << e.what();
  }
  EXPECT_EQ(server_->counters().programs_accepted, 0u);
}

TEST_F(UrArmLinkTest, NoStateIsATimeout) {
  UrArmLink link(LinkConfig(false));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  loop_->Pause(true);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  while (link.WaitState(s, 0.05)) {
  }
  EXPECT_NE(std::string(link.failure_reason()).find("no data package within 0.050 s"), std::string::npos)
      << link.failure_reason();
}

TEST_F(UrArmLinkTest, AfterATimeoutAStopStillReachesTheProgram) {
  UrArmLink link(LinkConfig(true));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  ASSERT_TRUE(link.SendMotion(UrMotion::kServoJ, {0.1, 0, 0, 0, 0, 0}));
  loop_->Pause(true);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  while (link.WaitState(s, 0.02)) {
  }
  const std::uint64_t inputs_before = server_->counters().rtde_inputs_received;
  EXPECT_FALSE(link.SendMotion(UrMotion::kStop, {}));  // the link failed, the stop goes out anyway
  // The loop may only step once the server holds the stop (the socket delivers it asynchronously).
  const auto received_by = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (server_->counters().rtde_inputs_received == inputs_before &&
         std::chrono::steady_clock::now() < received_by) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_GT(server_->counters().rtde_inputs_received, inputs_before);
  const std::size_t before = loop_->steps().size();
  loop_->Pause(false);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (loop_->steps().size() < before + 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const auto steps = loop_->steps();
  ASSERT_GE(steps.size(), before + 1);
  EXPECT_EQ(steps[before].motion, UrMotion::kStop);
  EXPECT_EQ(steps[before].state, UrProgramState::kRunning);  // the bridge's stop, not the watchdog's
}

TEST_F(UrArmLinkTest, AClosedLinkIsReported) {
  UrArmLink link(LinkConfig(false));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  loop_->Halt();
  server_->Stop();
  while (link.WaitState(s, 1.0)) {
  }
  EXPECT_NE(std::string(link.failure_reason()).find("connection closed by peer"), std::string::npos)
      << link.failure_reason();
}

TEST_F(UrArmLinkTest, ADroppedConnectionFailsTheLinkAndTheWatchdogStopsTheArm) {
  UrArmLink link(LinkConfig(true));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  ASSERT_TRUE(link.SendMotion(UrMotion::kServoJ, {0.1, 0, 0, 0, 0, 0}));
  server_->DropRtdeClients();
  bool failed = false;
  for (int i = 0; i < 50 && !failed; ++i) {
    failed = !link.WaitState(s, 1.0);
    if (!failed) link.SendMotion(UrMotion::kServoJ, {0.1, 0, 0, 0, 0, 0});
  }
  ASSERT_TRUE(failed);
  const std::string reason = link.failure_reason();
  EXPECT_TRUE(reason.find("connection closed by peer") != std::string::npos ||
              reason.find("Connection reset by peer") != std::string::npos)
      << reason;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (server_->counters().watchdog_stops == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(server_->counters().watchdog_stops, 1u);
}

TEST_F(UrArmLinkTest, AMalformedPackageFailsTheLinkInOneLine) {
  UrArmLink link(LinkConfig(false));
  link.Connect();
  UrArmState s;
  ASSERT_TRUE(link.WaitState(s, 1.0));
  loop_->Pause(true);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  server_->SendRawToRtdeClients({0x00, 0x02, 'U'});
  while (link.WaitState(s, 1.0)) {
  }
  EXPECT_NE(std::string(link.failure_reason()).find("package size 2 is below the 3-byte header"), std::string::npos)
      << link.failure_reason();
}

TEST_F(UrArmLinkTest, ASecondMotionClientGetsInUse) {
  UrArmLink first(LinkConfig(true));
  first.Connect();
  UrArmLink second(LinkConfig(true));
  try {
    second.Connect();
    FAIL();
  } catch (const HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("IN_USE"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("input_int_register_24"), std::string::npos) << e.what();
  }
  UrArmLink watcher(LinkConfig(false));  // a dry run claims no inputs: it may watch
  EXPECT_NO_THROW(watcher.Connect());
}

TEST_F(UrArmLinkTest, OtherProgramsAreRejectedAndCounted) {
  server_->SetRobotMode(UrRobotMode::kRunning);
  SendUrScript("127.0.0.1", server_->secondary_port(), "def other():\n  movej([0,0,0,0,0,0])\nend\n", 3.0);
  SendUrScript("127.0.0.1", server_->primary_port(), "stopj(2)\n", 3.0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (server_->counters().programs_rejected < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(server_->counters().programs_rejected, 2u);
  EXPECT_EQ(server_->counters().programs_accepted, 0u);
  EXPECT_FALSE(server_->status().program_running);
  EXPECT_TRUE(ServerLogHas("secondary port: program rejected, not run: no '# slipsim control program v1' line"));
  EXPECT_TRUE(ServerLogHas("primary port: script line rejected, not run: 'stopj(2)'"));
}

TEST_F(UrArmLinkTest, InvalidConfigIsRefusedAtConstruction) {
  UrArmLinkConfig c = LinkConfig(true);
  c.lookahead_time_s = 0.5;
  EXPECT_ANY_THROW(UrArmLink{c});
  c = LinkConfig(true);
  c.host.clear();
  EXPECT_THROW(UrArmLink{c}, HardwareError);
}

}  // namespace
}  // namespace slip::hw

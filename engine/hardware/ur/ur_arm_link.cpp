#include "engine/hardware/ur/ur_arm_link.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "engine/hardware/ur/rtde_client.h"
#include "engine/hardware/ur/ur_control_program.h"
#include "engine/hardware/ur/ur_dashboard_client.h"
#include "engine/hardware/ur/ur_dashboard_protocol.h"
#include "engine/hardware/ur/ur_script_sender.h"

namespace slip::hw {
namespace {

using Clock = std::chrono::steady_clock;

// Output recipe, in this order.
enum Out : std::size_t {
  kTimestamp, kActualQ, kActualQd, kTargetQ, kTcpPose, kRobotMode, kSafetyMode, kRuntimeState, kSpeedScaling,
  kProgramStateRegister, kOutputCount,
};
// Input recipe, in this order.
enum In : std::size_t { kCommand, kCounter, kTarget0, kInputCount = kTarget0 + 6 };

constexpr std::uint32_t kPlaying = 2;

bool SafetyAllowsMotion(std::int32_t mode) {
  return mode == static_cast<std::int32_t>(UrSafetyMode::kNormal) ||
         mode == static_cast<std::int32_t>(UrSafetyMode::kReduced);
}

const char* SafetyWords(std::int32_t mode) {
  switch (static_cast<UrSafetyMode>(mode)) {
    case UrSafetyMode::kProtectiveStop: return "the robot reports a protective stop";
    case UrSafetyMode::kSystemEmergencyStop:
    case UrSafetyMode::kRobotEmergencyStop: return "the robot reports an emergency stop";
    case UrSafetyMode::kSafeguardStop:
    case UrSafetyMode::kAutomaticModeSafeguardStop: return "the robot reports a safeguard stop";
    default: return "the robot is not in a safety mode that allows motion";
  }
}

}  // namespace

struct UrArmLink::Impl {
  UrArmLinkConfig config;
  UrControlProgramParams params;
  RtdeClient rtde;
  RtdeControllerVersion version;
  bool connected = false;
  bool failed = false;
  double granted_hz = 0.0;
  std::int32_t counter = 0;
  std::uint64_t motion_commands = 0;
  std::array<double, 6 * kOutputCount> out_values{};
  std::array<double, 6 * kInputCount> in_values{};
  char reason[240] = {};

  explicit Impl(UrArmLinkConfig c)
      : config(std::move(c)), rtde([this](const char* line) { Log(line); }) {}

  void Log(const char* line) const {
    if (config.log) {
      config.log(line);
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
  }

  std::string Where() const { return "ur arm " + config.host; }

  bool Fail(const char* format, const char* a = "", const char* b = "") noexcept {
    std::snprintf(reason, sizeof(reason), format, config.host.c_str(), a, b);
    failed = true;
    return false;
  }

  void Decode(UrArmState& s) const noexcept {
    const double* v = out_values.data();
    s.timestamp = v[6 * kTimestamp];
    for (std::size_t i = 0; i < 6; ++i) {
      s.actual_q[i] = v[6 * kActualQ + i];
      s.actual_qd[i] = v[6 * kActualQd + i];
      s.target_q[i] = v[6 * kTargetQ + i];
      s.actual_tcp_pose[i] = v[6 * kTcpPose + i];
    }
    s.robot_mode = static_cast<std::int32_t>(v[6 * kRobotMode]);
    s.safety_mode = static_cast<std::int32_t>(v[6 * kSafetyMode]);
    s.runtime_state = static_cast<std::uint32_t>(v[6 * kRuntimeState]);
    s.speed_scaling = v[6 * kSpeedScaling];
    s.program_state = s.runtime_state == kPlaying ? static_cast<std::int32_t>(v[6 * kProgramStateRegister])
                                                  : static_cast<std::int32_t>(UrProgramState::kNotRunning);
  }

  bool Send(UrCommandWord command, const std::array<double, 6>* q) noexcept {
    in_values[6 * kCommand] = static_cast<double>(command);
    counter = counter == 1000000000 ? 1 : counter + 1;
    in_values[6 * kCounter] = counter;
    if (q) {
      for (std::size_t i = 0; i < 6; ++i) in_values[6 * (kTarget0 + i)] = (*q)[i];
    }
    if (!rtde.SendInputs(0, in_values.data())) return Fail("ur arm %s: %s", rtde.error());
    return true;
  }

  void SendBestEffortStop() noexcept {
    in_values[6 * kCommand] = static_cast<double>(UrCommandWord::kStop);
    counter = counter == 1000000000 ? 1 : counter + 1;
    in_values[6 * kCounter] = counter;
    rtde.SendInputs(0, in_values.data());
  }

  void PrepareRobot() {
    UrDashboardClient dashboard;
    dashboard.Connect(config.host, config.dashboard_port, config.connect_timeout_s);
    const UrSafetyMode safety = dashboard.SafetyMode();
    if (!SafetyAllowsMotion(static_cast<std::int32_t>(safety))) {
      throw HardwareError(Where() + ": safety mode " + dashboard::SafetyModeName(safety) + ": " +
                          SafetyWords(static_cast<std::int32_t>(safety)) +
                          "; inspect the cause, then clear it on the teach pendant");
    }
    UrRobotMode mode = dashboard.RobotMode();
    Log((Where() + ": robot mode " + dashboard::RobotModeName(mode) + ", safety mode " +
         dashboard::SafetyModeName(safety))
            .c_str());
    if (!config.allow_motion || mode == UrRobotMode::kRunning) return;
    if (mode == UrRobotMode::kNoController || mode == UrRobotMode::kDisconnected || mode == UrRobotMode::kBooting ||
        mode == UrRobotMode::kConfirmSafety || mode == UrRobotMode::kUpdatingFirmware) {
      throw HardwareError(Where() + ": robot mode " + dashboard::RobotModeName(mode) + ": the controller is not ready");
    }
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(config.power_on_timeout_s));
    if (mode == UrRobotMode::kPowerOff) {
      Log((Where() + ": power on").c_str());
      dashboard.PowerOn();
    }
    bool released = false;
    while ((mode = dashboard.RobotMode()) != UrRobotMode::kRunning) {
      if (mode == UrRobotMode::kIdle && !released) {
        Log((Where() + ": brake release").c_str());
        dashboard.BrakeRelease();
        released = true;
      }
      if (Clock::now() > deadline) {
        throw HardwareError(Where() + ": robot mode " + dashboard::RobotModeName(mode) + " after power on and brake release, not RUNNING within " +
                            std::to_string(config.power_on_timeout_s) + " s");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  void StartProgram() {
    in_values.fill(0.0);
    if (!Send(UrCommandWord::kHold, nullptr)) throw HardwareError(reason);
    SendUrScript(config.host, config.script_port, GenerateUrControlProgram(params), config.connect_timeout_s);
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(config.program_start_timeout_s));
    UrArmState s;
    while (Clock::now() < deadline) {
      const auto r = rtde.ReceiveData(out_values.data(), config.connect_timeout_s);
      if (r != RtdeClient::Receive::kData) throw HardwareError(Where() + ": " + rtde.error());
      Decode(s);
      if (!SafetyAllowsMotion(s.safety_mode)) {
        throw HardwareError(Where() + ": safety mode " +
                            dashboard::SafetyModeName(static_cast<UrSafetyMode>(s.safety_mode)) + ": " +
                            SafetyWords(s.safety_mode));
      }
      if (s.program_state == static_cast<std::int32_t>(UrProgramState::kRunning)) return;
      if (!Send(UrCommandWord::kHold, nullptr)) throw HardwareError(reason);
    }
    throw HardwareError(Where() + ": the control program did not report running within " +
                        std::to_string(config.program_start_timeout_s) + " s (robot mode " +
                        dashboard::RobotModeName(static_cast<UrRobotMode>(s.robot_mode)) +
                        ", runtime state " + std::to_string(s.runtime_state) +
                        "; the controller's log says why)");
  }
};

UrArmLink::UrArmLink(UrArmLinkConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {
  const UrArmLinkConfig& c = impl_->config;
  // servoj t 0 = the controller's control period, known at Connect; checked here as a CB3's
  impl_->params = UrControlProgramParams{c.servoj_time_s > 0.0 ? c.servoj_time_s : 1.0 / 125.0, c.lookahead_time_s,
                                         c.servoj_gain, c.stop_deceleration, c.watchdog_cycles, c.register_base};
  ValidateUrControlProgramParams(impl_->params);
  if (c.host.empty()) throw HardwareError("ur arm: no robot host given");
  if (c.frequency_hz < 0.0) throw HardwareError("ur arm " + c.host + ": frequency_hz must be >= 0");
}

UrArmLink::~UrArmLink() { Disconnect(); }

void UrArmLink::Connect() {
  Impl& s = *impl_;
  Disconnect();
  s.failed = false;
  s.reason[0] = '\0';
  s.counter = 0;
  s.PrepareRobot();
  s.rtde.Connect(s.config.host, s.config.rtde_port, s.config.connect_timeout_s);
  s.version = s.rtde.GetControllerVersion();
  const double max_hz = s.version.major < 5 ? 125.0 : 500.0;
  const double hz = s.config.frequency_hz == 0.0 ? max_hz : s.config.frequency_hz;
  if (hz > max_hz) {
    throw HardwareError(s.Where() + ": frequency " + std::to_string(hz) + " Hz above the controller's " +
                        std::to_string(max_hz) + " Hz");
  }
  // the controller sends every divider-th control cycle (v1 has no frequency: every cycle)
  const int divider = s.rtde.protocol() >= 2 ? static_cast<int>(std::floor(max_hz / hz + 1e-9)) : 1;
  if (s.config.allow_motion && s.config.watchdog_cycles < 2) {
    throw HardwareError(s.Where() + ": a watchdog of " + std::to_string(s.config.watchdog_cycles) +
                        " cycle trips between two of the bridge's counter changes: give it at least 2");
  }
  // the program counts control cycles; the bridge changes the counter once per state package
  s.params.watchdog_cycles = s.config.watchdog_cycles * divider;
  s.granted_hz = max_hz / divider;
  if (s.config.servoj_time_s == 0.0) s.params.servoj_time_s = 1.0 / max_hz;
  const std::string base = std::to_string(s.config.register_base + kUrStateRegister);
  s.rtde.SetupOutputs({"timestamp", "actual_q", "actual_qd", "target_q", "actual_TCP_pose", "robot_mode",
                       "safety_mode", "runtime_state", "speed_scaling", "output_int_register_" + base},
                      hz);
  if (s.config.allow_motion) {
    const int b = s.config.register_base;
    std::vector<std::string> inputs = {"input_int_register_" + std::to_string(b + kUrCommandRegister),
                                       "input_int_register_" + std::to_string(b + kUrCounterRegister)};
    for (int i = 0; i < 6; ++i) inputs.push_back("input_double_register_" + std::to_string(b + kUrTargetRegister + i));
    s.rtde.SetupInputs(inputs);
  }
  s.rtde.Start();
  s.connected = true;
  char line[200];
  std::snprintf(line, sizeof(line), "ur arm %s: RTDE v%d, controller %s, %.1f Hz, %s", s.config.host.c_str(),
                s.rtde.protocol(), controller_version().c_str(), s.granted_hz,
                s.config.allow_motion ? "motion allowed" : "dry run (no motion is sent)");
  s.Log(line);
  if (s.config.allow_motion) {
    try {
      s.StartProgram();
    } catch (...) {
      Disconnect();
      throw;
    }
  }
}

void UrArmLink::Disconnect() noexcept {
  Impl& s = *impl_;
  if (s.connected && s.config.allow_motion) s.SendBestEffortStop();
  s.rtde.Close();
  s.connected = false;
}

double UrArmLink::frequency_hz() const noexcept { return impl_->granted_hz; }

bool UrArmLink::WaitState(UrArmState& out, double timeout_s) noexcept {
  Impl& s = *impl_;
  if (!s.connected) return s.Fail("ur arm %s: not connected");
  if (s.failed) return false;
  const auto r = s.rtde.ReceiveData(s.out_values.data(), timeout_s);
  if (r != RtdeClient::Receive::kData) return s.Fail("ur arm %s: %s", s.rtde.error());
  s.Decode(out);
  if (!SafetyAllowsMotion(out.safety_mode)) {
    return s.Fail("ur arm %s: %s (safety mode %s)", SafetyWords(out.safety_mode),
                  dashboard::SafetyModeName(static_cast<UrSafetyMode>(out.safety_mode)));
  }
  if (s.config.allow_motion) {
    if (out.program_state == static_cast<std::int32_t>(UrProgramState::kWatchdogStop)) {
      return s.Fail("ur arm %s: the control program's watchdog stopped the arm (the bridge's counter stalled)");
    }
    if (out.runtime_state != kPlaying) {
      return s.Fail("ur arm %s: the control program is no longer running (robot mode %s)",
                    dashboard::RobotModeName(static_cast<UrRobotMode>(out.robot_mode)));
    }
  }
  return true;
}

bool UrArmLink::SendMotion(UrMotion motion, const std::array<double, 6>& q) noexcept {
  Impl& s = *impl_;
  if (!s.connected) return s.Fail("ur arm %s: not connected");
  if (s.failed) {
    // best effort: a stop still goes out if the socket takes it (the program's watchdog is the backstop)
    if (motion == UrMotion::kStop && s.config.allow_motion) s.SendBestEffortStop();
    return false;
  }
  if (motion == UrMotion::kServoJ) {
    for (double v : q) {
      if (!std::isfinite(v)) {
        if (s.config.allow_motion) s.Send(UrCommandWord::kStop, nullptr);
        return s.Fail("ur arm %s: refused a non-finite joint target (sent stop)");
      }
    }
  }
  if (motion != UrMotion::kHold) ++s.motion_commands;
  if (!s.config.allow_motion) return true;
  switch (motion) {
    case UrMotion::kServoJ: return s.Send(UrCommandWord::kServoJ, &q);
    case UrMotion::kStop: return s.Send(UrCommandWord::kStop, nullptr);
    case UrMotion::kHold: return s.Send(UrCommandWord::kHold, nullptr);
  }
  return false;
}

std::uint64_t UrArmLink::motion_commands_sent() const noexcept { return impl_->motion_commands; }

const char* UrArmLink::failure_reason() const noexcept { return impl_->reason; }

const UrArmLinkConfig& UrArmLink::config() const noexcept { return impl_->config; }

std::string UrArmLink::controller_version() const {
  const RtdeControllerVersion& v = impl_->version;
  return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.bugfix) + "." +
         std::to_string(v.build);
}

int UrArmLink::protocol_version() const noexcept { return impl_->rtde.protocol(); }

}  // namespace slip::hw

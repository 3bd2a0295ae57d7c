#include "engine/hardware/ur/ur_sim_server.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>

#include "engine/hardware/ur/rtde_server.h"
#include "engine/hardware/ur/ur_control_program.h"
#include "engine/hardware/ur/ur_dashboard_protocol.h"
#include "engine/hardware/ur/ur_line_server.h"
#include "engine/hardware/ur/ur_program_executor.h"

namespace slip::hw {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kProgramName = "slipsim_control";

bool SafetyAllowsMotion(UrSafetyMode mode) { return mode == UrSafetyMode::kNormal || mode == UrSafetyMode::kReduced; }

std::uint32_t SafetyStatusBits(UrSafetyMode mode) {
  const int m = static_cast<int>(mode);
  std::uint32_t bits = 0;
  if (m >= 1 && m <= 9) bits |= 1u << (m - 1);
  if (mode == UrSafetyMode::kSystemEmergencyStop || mode == UrSafetyMode::kRobotEmergencyStop) bits |= 1u << 7;
  if (!SafetyAllowsMotion(mode)) bits |= 1u << 10;
  return bits;
}

bool Powered(UrRobotMode mode) {
  return mode == UrRobotMode::kPowerOn || mode == UrRobotMode::kIdle || mode == UrRobotMode::kRunning ||
         mode == UrRobotMode::kBackdrive;
}

}  // namespace

struct UrSimServer::Impl {
  UrSimServerConfig config;
  RtdeServer rtde;
  UrLineServer scripts;    // 0 primary, 1 secondary
  UrLineServer dashboard;
  bool started = false;

  mutable std::mutex mutex;
  UrControllerStatus status;
  Clock::time_point protective_stop_at{};
  std::optional<UrControlProgramParams> program;  // the last accepted program ("loaded")
  std::optional<UrProgramExecutor> executor;      // while it runs
  std::array<std::int32_t, 48> output_ints{};
  UrSimServerCounters counters;
  std::map<int, std::string> script_text;         // per script client: the program being received
  std::map<int, bool> in_program;

  explicit Impl(UrSimServerConfig c)
      : config(std::move(c)),
        rtde(RtdeServerConfig{config.bind_address, config.rtde_port, config.frequency_hz,
                              RtdeControllerVersion{config.version.major, config.version.minor,
                                                    config.version.bugfix, config.version.build},
                              config.log}) {
    status.robot_mode = config.initial_robot_mode;
  }

  void Log(const std::string& line) const {
    if (config.log) {
      config.log(line);
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }

  // ---- programs (mutex held) ----

  void StopProgram(const std::string& why) {
    if (executor) Log("ur sim: program " + std::string(kProgramName) + " stopped: " + why);
    executor.reset();
    status.program_running = false;
  }

  bool RunProgram(const UrControlProgramParams& params, std::string& why) {
    if (status.robot_mode != UrRobotMode::kRunning) {
      why = std::string("robot mode is ") + dashboard::RobotModeName(status.robot_mode) + ", a program needs RUNNING";
      return false;
    }
    if (!SafetyAllowsMotion(status.safety_mode)) {
      why = std::string("safety mode is ") + dashboard::SafetyModeName(status.safety_mode);
      return false;
    }
    executor.emplace(params, rtde.inputs());
    output_ints[static_cast<std::size_t>(params.register_base + kUrStateRegister)] =
        static_cast<std::int32_t>(UrProgramState::kRunning);
    status.program_running = true;
    return true;
  }

  void ReceiveProgram(const std::string& where, const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex);
    UrControlProgramParams params;
    std::string why;
    if (!ParseUrControlProgram(text, params, why)) {
      ++counters.programs_rejected;
      Log("ur sim: " + where + ": program rejected, not run: " + why);
      return;
    }
    if (executor) StopProgram("replaced by a new program");
    if (!RunProgram(params, why)) {
      ++counters.programs_rejected;
      Log("ur sim: " + where + ": program rejected, not run: " + why);
      return;
    }
    program = params;
    ++counters.programs_accepted;
    Log("ur sim: " + where + ": running " + kProgramName + " (servoj t " + std::to_string(params.servoj_time_s) +
        " s, lookahead " + std::to_string(params.lookahead_time_s) + " s, gain " + std::to_string(params.gain) +
        ", watchdog " + std::to_string(params.watchdog_cycles) + " cycles, registers from " +
        std::to_string(params.register_base) + ")");
  }

  std::optional<std::string> OnScriptLine(int port, int client, const std::string& line) {
    const std::string where = std::string(port == 0 ? "primary" : "secondary") + " port";
    std::string& text = script_text[client];
    bool& inside = in_program[client];
    if (!inside) {
      if (line.empty()) return std::nullopt;
      if (line.rfind("def ", 0) == 0 || line.rfind("sec ", 0) == 0) {
        inside = true;
        text = line + "\n";
        return std::nullopt;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++counters.programs_rejected;
      Log("ur sim: " + where + ": script line rejected, not run: '" + line.substr(0, 80) +
          "' (only the bridge's control program runs here)");
      return std::nullopt;
    }
    text += line + "\n";
    if (line == "end") {
      inside = false;
      const std::string program_text = std::move(text);
      text.clear();
      ReceiveProgram(where, program_text);
    }
    return std::nullopt;
  }

  void OnScriptClose(int port, int client, const std::string& rest) {
    const bool partial = in_program[client] || !rest.empty();
    script_text.erase(client);
    in_program.erase(client);
    if (partial) {
      std::lock_guard<std::mutex> lock(mutex);
      ++counters.programs_rejected;
      Log(std::string("ur sim: ") + (port == 0 ? "primary" : "secondary") +
          " port: program rejected, not run: the connection closed before its 'end' line");
    }
  }

  // ---- dashboard ----

  std::string OnDashboard(const std::string& raw, bool& close) {
    namespace d = dashboard;
    std::string command = raw;
    while (!command.empty() && command.back() == ' ') command.pop_back();
    std::lock_guard<std::mutex> lock(mutex);
    ++counters.dashboard_commands;
    if (command == d::kRobotMode) return std::string(d::kRobotModeReplyPrefix) + d::RobotModeName(status.robot_mode);
    if (command == d::kSafetyMode) {
      return std::string(d::kSafetyModeReplyPrefix) + d::SafetyModeName(status.safety_mode);
    }
    if (command == d::kPowerOn) {
      if (!Powered(status.robot_mode)) status.robot_mode = UrRobotMode::kIdle;
      return std::string(d::kPowerOnReply);
    }
    if (command == d::kPowerOff) {
      StopProgram("power off");
      status.robot_mode = UrRobotMode::kPowerOff;
      return std::string(d::kPowerOffReply);
    }
    if (command == d::kBrakeRelease) {
      if (status.robot_mode == UrRobotMode::kIdle || status.robot_mode == UrRobotMode::kPowerOn) {
        status.robot_mode = UrRobotMode::kRunning;
      }
      return std::string(d::kBrakeReleaseReply);
    }
    if (command == d::kPlay) {
      std::string why;
      if (!program || executor || !RunProgram(*program, why)) return d::FailedToExecute(command);
      Log("ur sim: dashboard: " + std::string(kProgramName) + " started again");
      return std::string(d::kPlayReply);
    }
    if (command == d::kStop) {
      if (!executor) return d::FailedToExecute(command);
      StopProgram("dashboard stop");
      return std::string(d::kStopReply);
    }
    if (command == d::kRunning) return std::string(d::kRunningReplyPrefix) + (executor ? "true" : "false");
    if (command == d::kProgramState) {
      return std::string(executor ? "PLAYING " : "STOPPED ") + (program ? kProgramName : "<unnamed>");
    }
    if (command == d::kClosePopup) return std::string(d::kClosePopupReply);
    if (command == d::kCloseSafetyPopup) return std::string(d::kCloseSafetyPopupReply);
    if (command == d::kUnlockProtectiveStop) {
      if (status.safety_mode == UrSafetyMode::kProtectiveStop) {
        const double since = std::chrono::duration<double>(Clock::now() - protective_stop_at).count();
        if (since < config.protective_stop_unlock_delay_s) return std::string(d::kUnlockProtectiveStopTooEarly);
        status.safety_mode = UrSafetyMode::kNormal;
        Log("ur sim: dashboard: protective stop unlocked");
      }
      return std::string(d::kUnlockProtectiveStopReply);
    }
    if (command == d::kPolyscopeVersion) {
      const auto& v = config.version;
      return "URSoftware " + std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.bugfix) +
             "." + std::to_string(v.build) + " (slipsim)";
    }
    if (command == d::kGetRobotModel) return "UR5";
    if (command == d::kQuit) {
      close = true;
      return std::string(d::kQuitReply);
    }
    return d::CouldNotUnderstand(command);
  }
};

UrSimServer::UrSimServer(UrSimServerConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}

UrSimServer::~UrSimServer() { Stop(); }

void UrSimServer::Start() {
  Impl& s = *impl_;
  if (s.started) return;
  s.rtde.Start();
  try {
    UrLineServerHandlers scripts;
    scripts.on_line = [&s](int port, int client, const std::string& line, bool&) {
      return s.OnScriptLine(port, client, line);
    };
    scripts.on_close = [&s](int port, int client, const std::string& rest) { s.OnScriptClose(port, client, rest); };
    s.scripts.Start(s.config.bind_address, {s.config.primary_port, s.config.secondary_port}, std::move(scripts));
    UrLineServerHandlers dash;
    dash.on_connect = [](int, int) { return std::optional<std::string>(std::string(dashboard::kWelcome)); };
    dash.on_line = [&s](int, int, const std::string& line, bool& close) -> std::optional<std::string> {
      if (line.empty()) return std::nullopt;
      return s.OnDashboard(line, close);
    };
    s.dashboard.Start(s.config.bind_address, {s.config.dashboard_port}, std::move(dash));
  } catch (...) {
    s.scripts.Stop();
    s.rtde.Stop();
    throw;
  }
  s.started = true;
  s.Log("ur sim: listening on " + s.config.bind_address + ": rtde " + std::to_string(rtde_port()) + ", primary " +
        std::to_string(primary_port()) + ", secondary " + std::to_string(secondary_port()) + ", dashboard " +
        std::to_string(dashboard_port()));
}

void UrSimServer::Stop() noexcept {
  impl_->dashboard.Stop();
  impl_->scripts.Stop();
  impl_->rtde.Stop();
  impl_->started = false;
}

std::uint16_t UrSimServer::rtde_port() const noexcept { return impl_->rtde.port(); }
std::uint16_t UrSimServer::primary_port() const noexcept { return impl_->scripts.port(0); }
std::uint16_t UrSimServer::secondary_port() const noexcept { return impl_->scripts.port(1); }
std::uint16_t UrSimServer::dashboard_port() const noexcept { return impl_->dashboard.port(0); }

void UrSimServer::PublishState(const UrArmState& state) {
  RtdeOutputSnapshot snap;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    const UrControllerStatus& st = impl_->status;
    snap.arm = state;
    snap.arm.timestamp = state.timestamp + impl_->config.boot_time_s;
    snap.arm.robot_mode = static_cast<std::int32_t>(st.robot_mode);
    snap.arm.safety_mode = static_cast<std::int32_t>(st.safety_mode);
    snap.arm.runtime_state = st.program_running ? 2u : 1u;
    snap.robot_status_bits = (Powered(st.robot_mode) ? 1u : 0u) | (st.program_running ? 2u : 0u);
    snap.safety_status_bits = SafetyStatusBits(st.safety_mode);
    snap.output_ints = impl_->output_ints;
    if (impl_->program) {
      snap.arm.program_state = impl_->output_ints[static_cast<std::size_t>(impl_->program->register_base)];
    }
  }
  impl_->rtde.Publish(snap);
}

bool UrSimServer::WaitForInputs(double timeout_s) { return impl_->rtde.WaitForInputs(timeout_s); }

UrProgramStep UrSimServer::StepProgram() {
  const UrInputRegisters registers = impl_->rtde.inputs();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Impl& s = *impl_;
  UrProgramStep step;
  if (!SafetyAllowsMotion(s.status.safety_mode) || (s.status.robot_mode != UrRobotMode::kRunning && s.executor)) {
    if (s.executor) s.StopProgram(std::string("safety mode ") + dashboard::SafetyModeName(s.status.safety_mode) +
                                  ", robot mode " + dashboard::RobotModeName(s.status.robot_mode));
    step.motion = UrMotion::kStop;
    return step;
  }
  if (!s.executor) return step;
  const UrControlProgramParams& p = s.executor->params();
  const UrProgramCycle cycle = s.executor->Step(registers);
  s.output_ints[static_cast<std::size_t>(p.register_base + kUrStateRegister)] = static_cast<std::int32_t>(cycle.state);
  if (cycle.executed_motion) ++s.counters.motion_commands_executed;
  if (cycle.watchdog_tripped) {
    ++s.counters.watchdog_stops;
    s.Log("ur sim: " + std::string(kProgramName) + ": watchdog stop, the counter in input_int_register_" +
          std::to_string(p.register_base + kUrCounterRegister) + " did not change for " +
          std::to_string(p.watchdog_cycles) + " cycles");
  }
  step.state = cycle.state;
  step.motion = cycle.motion;
  step.has_target = cycle.has_target;
  step.q = cycle.q;
  step.servoj_time_s = p.servoj_time_s;
  step.lookahead_time_s = p.lookahead_time_s;
  step.gain = p.gain;
  step.stop_deceleration = p.stop_deceleration;
  return step;
}

UrControllerStatus UrSimServer::status() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->status;
}

void UrSimServer::SetRobotMode(UrRobotMode mode) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->status.robot_mode = mode;
}

void UrSimServer::TriggerProtectiveStop() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->status.safety_mode = UrSafetyMode::kProtectiveStop;
  impl_->protective_stop_at = Clock::now();
  impl_->StopProgram("protective stop");
  impl_->Log("ur sim: protective stop");
}

void UrSimServer::SetSafetyMode(UrSafetyMode mode) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->status.safety_mode = mode;
  if (mode == UrSafetyMode::kProtectiveStop) impl_->protective_stop_at = Clock::now();
  if (!SafetyAllowsMotion(mode)) impl_->StopProgram(std::string("safety mode ") + dashboard::SafetyModeName(mode));
}

void UrSimServer::DropRtdeClients() { impl_->rtde.DropClients(); }

void UrSimServer::SendRawToRtdeClients(const std::vector<std::uint8_t>& bytes) { impl_->rtde.SendRaw(bytes); }

UrSimServerCounters UrSimServer::counters() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  UrSimServerCounters c = impl_->counters;
  c.rtde_connections = impl_->rtde.connections_accepted();
  c.rtde_inputs_received = impl_->rtde.inputs_received();
  return c;
}

}  // namespace slip::hw

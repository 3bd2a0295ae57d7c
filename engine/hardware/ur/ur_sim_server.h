#pragma once
// UrSimServer: a UR controller box in front of a simulated arm, as `slipsim serve` drives it. It
// speaks RTDE (30004), accepts the bridge's control program on the primary and secondary ports
// (30001/30002) and runs its register semantics, and answers the dashboard (29999). Each service runs
// its own thread; the simulation loop calls PublishState / WaitForInputs / StepProgram once per
// controller cycle, and paces itself: at real time (a cycle every 8 ms), or lock-stepped to the bridge
// (WaitForInputs before each step). Every public method is thread-safe.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/hardware/hardware_links.h"

namespace slip::hw {

struct UrControllerVersion {
  std::uint32_t major = 3, minor = 15, bugfix = 8, build = 106339;  ///< a CB3 with the 24..47 registers
};

struct UrSimServerConfig {
  std::string bind_address = "127.0.0.1";
  std::uint16_t rtde_port = 30004;       ///< 0 = the OS picks (tests); read back with rtde_port()
  std::uint16_t primary_port = 30001;
  std::uint16_t secondary_port = 30002;
  std::uint16_t dashboard_port = 29999;
  double frequency_hz = 125.0;           ///< [Hz] control rate; the most an RTDE client may ask for
  UrControllerVersion version;
  /// [s] added to every published timestamp: the controller booted this long before the simulation
  /// (URCL waits for timestamp >= 40 s before it trusts the robot).
  double boot_time_s = 42.0;
  UrRobotMode initial_robot_mode = UrRobotMode::kPowerOff;
  /// [s] a protective stop can be unlocked this long after it occurred (5 s on the robot; tests: 0).
  double protective_stop_unlock_delay_s = 5.0;
  /// One line per event (client connected, program accepted/rejected, text messages); called from the
  /// server threads. Empty = stderr.
  std::function<void(const std::string& line)> log;
};

/// The controller-side state the dashboard shows and changes.
struct UrControllerStatus {
  UrRobotMode robot_mode = UrRobotMode::kPowerOff;
  UrSafetyMode safety_mode = UrSafetyMode::kNormal;
  bool program_running = false;          ///< runtime_state PLAYING (the control program is looping)
};

/// What the executed control program asks of the arm this cycle.
struct UrProgramStep {
  UrProgramState state = UrProgramState::kNotRunning;
  UrMotion motion = UrMotion::kHold;
  bool has_target = false;               ///< a servoj target exists (kHold keeps servoing to it)
  std::array<double, 6> q{};             ///< [rad] servoj target (kServoJ, or kHold with has_target)
  double servoj_time_s = 0.0;            ///< [s] servoj t from the program text
  double lookahead_time_s = 0.0;         ///< [s]
  double gain = 0.0;                     ///< [-]
  double stop_deceleration = 0.0;        ///< [rad/s^2] for kStop
};

struct UrSimServerCounters {
  std::uint64_t motion_commands_executed = 0;  ///< servoj and stopj the program executed (StepProgram)
  std::uint64_t programs_accepted = 0;
  std::uint64_t programs_rejected = 0;         ///< not the bridge's program, or the robot could not run it
  std::uint64_t watchdog_stops = 0;
  std::uint64_t rtde_connections = 0;          ///< accepted since Start
  std::uint64_t rtde_inputs_received = 0;      ///< input data packages
  std::uint64_t dashboard_commands = 0;
};

class UrSimServer {
 public:
  explicit UrSimServer(UrSimServerConfig config);
  ~UrSimServer();  ///< Stop()
  UrSimServer(const UrSimServer&) = delete;
  UrSimServer& operator=(const UrSimServer&) = delete;

  /// Binds every port and starts the service threads. Throws HardwareError (e.g. port in use).
  void Start();
  /// Closes every connection and joins the threads. Idempotent.
  void Stop() noexcept;

  std::uint16_t rtde_port() const noexcept;
  std::uint16_t primary_port() const noexcept;
  std::uint16_t secondary_port() const noexcept;
  std::uint16_t dashboard_port() const noexcept;

  /// Once per controller cycle: sends a data package to every RTDE client whose output recipe is
  /// started (at its frequency divider). The server owns robot_mode, safety_mode, runtime_state and
  /// the output registers; the rest of `state` is the simulated arm (timestamp from 0 at the start).
  void PublishState(const UrArmState& state);
  /// Lock-step: waits until every started client that streams inputs has sent one since the last
  /// PublishState. True at once when none does; false on timeout [s].
  bool WaitForInputs(double timeout_s);
  /// Runs one cycle of the accepted control program on the current input registers.
  UrProgramStep StepProgram();

  UrControllerStatus status() const;
  void SetRobotMode(UrRobotMode mode);
  /// Protective stop: safety mode PROTECTIVE_STOP and the program stops (what the dashboard's
  /// `unlock protective stop` clears, 5 s after it occurred, as on the robot).
  void TriggerProtectiveStop();
  void SetSafetyMode(UrSafetyMode mode);
  UrSimServerCounters counters() const;

  /// Fault injection: closes every RTDE connection (the bridge sees its link closed).
  void DropRtdeClients();
  /// Fault injection: writes `bytes` as they are to every started RTDE client (e.g. a malformed package).
  void SendRawToRtdeClients(const std::vector<std::uint8_t>& bytes);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slip::hw

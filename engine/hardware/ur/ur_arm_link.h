#pragma once
// UrArmLink: the UR arm as an ArmLink. State comes from RTDE (30004); motion goes through RTDE input
// registers to the control program (ur_control_program.h) that Connect uploads to the secondary port
// (30002); the dashboard (29999) checks and prepares the robot. Single-threaded: WaitState and
// SendMotion do the socket I/O in the caller's thread, allocation-free after Connect.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "engine/hardware/hardware_links.h"

namespace slip::hw {

struct UrArmLinkConfig {
  std::string host = "127.0.0.1";      ///< the controller's address
  std::uint16_t rtde_port = 30004;
  std::uint16_t script_port = 30002;   ///< where the control program is uploaded (secondary interface)
  std::uint16_t dashboard_port = 29999;
  /// false = dry run: reads state, claims no input registers, uploads no program, never powers on,
  /// releases brakes or sends motion (SendMotion counts what it would have sent).
  bool allow_motion = false;
  double frequency_hz = 125.0;         ///< [Hz] requested RTDE output rate; 0 = the controller's maximum
  /// [s] servoj t; 0: one control period of the controller (8 ms on a CB3, 2 ms on an e-Series),
  /// the period the bridge's targets come at when it streams every cycle
  double servoj_time_s = 0.0;
  double lookahead_time_s = 0.1;       ///< [s] servoj lookahead_time, 0.03..0.2
  double servoj_gain = 300.0;          ///< [-] servoj gain, 100..2000
  double stop_deceleration = 4.0;      ///< [rad/s^2] stopj deceleration for kStop and the watchdog
  /// The program stops the arm when the bridge's cycle counter has not changed for this many of the
  /// bridge's cycles (state packages; the program counts watchdog_cycles x the frequency divider
  /// control cycles): at 125 Hz, 5 = 40 ms. At least 2 with motion allowed.
  int watchdog_cycles = 5;
  /// First RTDE input/output register the link uses (24..47 are the RTDE clients' range since CB3 3.9;
  /// 0..23 may be held by a fieldbus).
  int register_base = 24;
  double connect_timeout_s = 2.0;      ///< [s] per TCP connect and per reply during Connect
  double program_start_timeout_s = 5.0;///< [s] for the uploaded program to report running
  double power_on_timeout_s = 30.0;    ///< [s] for power on + brake release to reach RUNNING
  /// Where text messages from the robot and connection progress go (one line each, no newline).
  /// Empty = stderr. Called from the caller's thread; must not throw.
  std::function<void(const char* line)> log;
};

class UrArmLink final : public ArmLink {
 public:
  explicit UrArmLink(UrArmLinkConfig config);
  ~UrArmLink() override;

  /// Dashboard: robot mode and safety mode (protective stop or e-stop -> HardwareError with the mode);
  /// with motion allowed, power on and brake release until RUNNING. RTDE: protocol v2 (v1 fallback),
  /// controller version, output recipe, input recipe (motion only), start. With motion allowed:
  /// uploads the control program and waits until it reports running. Throws HardwareError.
  void Connect() override;
  void Disconnect() noexcept override;
  double frequency_hz() const noexcept override;
  /// Fails with one line on: timeout ("... no data package within 0.016 s"), link closed, bad bytes, a
  /// protective or emergency stop reported by the robot, or the program no longer running (motion).
  bool WaitState(UrArmState& out, double timeout_s) noexcept override;
  /// On a failed link it returns false; a kStop is then still written if the socket takes it (the
  /// control program's watchdog stops the arm in any case). Disconnect also sends a stop.
  bool SendMotion(UrMotion motion, const std::array<double, 6>& q) noexcept override;
  std::uint64_t motion_commands_sent() const noexcept override;
  const char* failure_reason() const noexcept override;

  const UrArmLinkConfig& config() const noexcept;
  /// The controller's version as RTDE reported it ("3.15.8.106339").
  std::string controller_version() const;
  /// RTDE protocol version in use (2, or 1 after the fallback).
  int protocol_version() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slip::hw

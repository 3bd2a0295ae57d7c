#pragma once
// The three links the hardware bridge composes into a RobotInterface (HardwareRobot), each one a
// device behind its own protocol: the UR arm (RTDE state + a register-driven control program), the
// Robotiq 2F-85 (URCap socket or Modbus RTU) and the tactile fingertips (USB serial stream).
// Implementations live next to their protocol (ur/, robotiq/, fingertips/); tests use in-memory fakes.
//
// Contract of every link:
// - Connect() throws HardwareError with one line naming the device and the problem;
// - after Connect, the calls below neither throw nor allocate on the steady path; they return false
//   when the link failed, and failure_reason() then says why in one line (stays valid until the next call);
// - a failed link stays failed until Disconnect() + Connect().

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/core/robotiq_registers.h"
#include "engine/core/tactile_frame.h"

namespace slip::hw {

/// A device could not be reached or spoke out of protocol. what() is one line naming the device
/// (address or path) and the problem. The CLI prints it and exits non-zero.
class HardwareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// UR robot modes (RTDE robot_mode) the bridge acts on.
enum class UrRobotMode : std::int32_t {
  kNoController = -1, kDisconnected = 0, kConfirmSafety = 1, kBooting = 2, kPowerOff = 3,
  kPowerOn = 4, kIdle = 5, kBackdrive = 6, kRunning = 7, kUpdatingFirmware = 8,
};

/// UR safety modes (RTDE safety_mode) the bridge acts on.
enum class UrSafetyMode : std::int32_t {
  kNormal = 1, kReduced = 2, kProtectiveStop = 3, kRecovery = 4, kSafeguardStop = 5,
  kSystemEmergencyStop = 6, kRobotEmergencyStop = 7, kViolation = 8, kFault = 9,
  kValidateJointId = 10, kUndefined = 11, kAutomaticModeSafeguardStop = 12, kSystemThreePositionEnablingStop = 13,
};

/// State of the bridge's control program as it reports it in an output int register.
enum class UrProgramState : std::int32_t {
  kNotRunning = 0,   ///< no program, or it ended
  kRunning = 1,      ///< looping: servoj to the latest targets or holding
  kWatchdogStop = 2, ///< the input registers stopped changing: it stopped the arm itself
};

/// One RTDE output package, the fields the bridge subscribes to (names as in UR's RTDE guide).
struct UrArmState {
  double timestamp = 0.0;                      ///< [s] controller time since boot
  std::array<double, 6> actual_q{};            ///< [rad]
  std::array<double, 6> actual_qd{};           ///< [rad/s]
  std::array<double, 6> target_q{};            ///< [rad]
  std::array<double, 6> actual_tcp_pose{};     ///< x, y, z [m], rotation vector rx, ry, rz [rad], base frame
  std::int32_t robot_mode = -1;                ///< UrRobotMode
  std::int32_t safety_mode = 0;                ///< UrSafetyMode
  std::uint32_t runtime_state = 0;             ///< 0 stopping, 1 stopped, 2 playing, 3 pausing, 4 paused, 5 resuming
  double speed_scaling = 0.0;                  ///< [-] 0..1
  std::int32_t program_state = 0;              ///< UrProgramState, from the control program's output register
};

/// What the bridge asks of the arm in one cycle.
enum class UrMotion : std::uint8_t {
  kHold,    ///< the control program keeps its latest servoj target (or stays still)
  kServoJ,  ///< servoj to the given joint targets
  kStop,    ///< stopj: brake along the joint trajectory and stay stopped
};

class ArmLink {
 public:
  virtual ~ArmLink() = default;
  /// Connects (RTDE handshake, recipes, start; uploads the control program when motion is allowed).
  virtual void Connect() = 0;
  virtual void Disconnect() noexcept = 0;
  /// RTDE output frequency the controller sends at [Hz]: its control rate (125 on CB3, 500 on
  /// e-Series) over the divider floor(rate / requested), e.g. 125 Hz on a CB3 asked for 100.
  virtual double frequency_hz() const noexcept = 0;
  /// Blocks until the next state package or `timeout_s` [s]; false on timeout or a broken link.
  virtual bool WaitState(UrArmState& out, double timeout_s) noexcept = 0;
  /// Sends this cycle's motion request (joint targets [rad] for kServoJ). Never sends motion when
  /// the link was opened without motion allowed (it returns true and counts what it would have sent).
  virtual bool SendMotion(UrMotion motion, const std::array<double, 6>& q) noexcept = 0;
  /// Motion requests that would have moved the arm but were not sent (dry run) or were sent.
  virtual std::uint64_t motion_commands_sent() const noexcept = 0;
  virtual const char* failure_reason() const noexcept = 0;
};

/// The 2F-85's request registers (Modbus output bytes / URCap variables ACT, GTO, POS, SPE, FOR).
struct RobotiqGripperRequest {
  std::uint8_t r_act = 1;  ///< rACT: 1 = activate
  std::uint8_t r_gto = 1;  ///< rGTO: 1 = go to the requested position
  std::uint8_t r_pr = 0;   ///< rPR: position request 0..255 (255 = closed)
  std::uint8_t r_sp = 0;   ///< rSP: speed 0..255
  std::uint8_t r_fr = 0;   ///< rFR: force 0..255
};

class GripperLink {
 public:
  virtual ~GripperLink() = default;
  /// Connects and activates the gripper if it is not (waits for gSTA == 3).
  virtual void Connect() = 0;
  virtual void Disconnect() noexcept = 0;
  virtual bool WriteRequest(const RobotiqGripperRequest& request) noexcept = 0;
  virtual bool ReadStatus(RobotiqGripperStatus& out) noexcept = 0;
  virtual const char* failure_reason() const noexcept = 0;
};

class TactileLink {
 public:
  virtual ~TactileLink() = default;
  /// Opens the device and starts streaming (AUTOSEND).
  virtual void Connect() = 0;
  /// Stops the stream and closes the device.
  virtual void Disconnect() noexcept = 0;
  /// The latest complete frame (static + dynamic of both fingers); `fresh` is true when it arrived
  /// since the previous call. frame.time is the host's receive time [s] on the steady clock.
  virtual bool Latest(TactileFrame& frame, bool& fresh) noexcept = 0;
  virtual const char* failure_reason() const noexcept = 0;
};

}  // namespace slip::hw

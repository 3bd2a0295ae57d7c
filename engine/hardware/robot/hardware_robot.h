#pragma once
// The real robot behind the control loop: a UR arm, a Robotiq 2F-85 and the tactile fingertips, each
// through its own link (hardware_links.h), composed into a RobotInterface that runs the same
// controllers as SimRobot. The robot-side semantics are engine/core's, as SimRobot uses them: the
// open-gripper tactile baseline (TactileBaseline), the tool rotation from the TCP pose and
// kToolRotation as servoj targets (grasp_frame.h, ToolRotationServo).
//
// Two clocks, as in a UR driver: the arm's RTDE state packages (the controller's frequency_hz(), at
// least the tick rate: 125 Hz on a CB3, 500 Hz on an e-Series) and the control tick
// (RobotDescription::tick_rate_hz), both on the controller's timestamps from the end of Connect.
// Each state package is one UR cycle: the tool rotation servo steps once and that cycle's target
// goes out (or the latest joint targets again, or a hold), from the latest command. Tick k is the
// first package at or after k / tick_rate_hz: Read returns it (obs.time = k / tick_rate_hz, the arm
// state that package's) and Write answers it with the new command; the packages before it Read
// answers itself with the previous command. So a command acts from the first UR cycle at or after
// its tick, as in the simulator. Every target the bridge sends passes ClientLimits first (per RTDE
// cycle). Stops, each ending the episode as kFailed with one line:
// - no arm state within two RTDE cycles, no fresh tactile frame in three ticks, a link that failed:
//   the arm is stopped (UrMotion::kStop) and the gripper closed (at the latest request's speed and
//   force: a closed grasp keeps the object), as far as the links still answer;
// - the arm's own stops (protective, safeguard, emergency, fault: any safety mode but normal and
//   reduced) and the control program's watchdog: the reason is the robot's safety mode by name, the
//   gripper is closed likewise.
// Without allow_motion (a dry run) nothing moves: the arm link sends no motion (it counts what it
// would) and gripper requests are counted, not written.

#include <array>
#include <cstdint>
#include <memory>

#include "engine/core/robot_interface.h"
#include "engine/core/tactile_baseline.h"
#include "engine/core/tool_rotation_servo.h"
#include "engine/hardware/hardware_links.h"
#include "engine/hardware/robot/client_limits.h"

namespace slip::hw {

struct HardwareRobotConfig {
  /// Joint limits and speed from the arm's URDF, the grasp frame from the gripper's pad frames (the
  /// same sources the simulator reads), the servo's acceleration limit; tick_rate_hz = the control
  /// tick [Hz] (at most the arm's RTDE frequency).
  RobotDescription description;
  ClientLimitsConfig limits;
  bool allow_motion = false;         ///< false: a dry run (no arm motion, no gripper write)
  double duration = 10.0;            ///< [s] episode length after Connect; then Read says kFinished
  int baseline_frames = 5;           ///< tactile frames averaged into the open-gripper baseline at Connect
  double baseline_timeout = 2.0;     ///< [s] Connect fails when the baseline takes longer
  int stale_arm_cycles = 2;          ///< RTDE cycles without a state before the arm is stopped (more only
                                     ///< where the state comes from a slow simulator on a shared machine)
  int stale_tactile_ticks = 3;       ///< ticks in a row without a fresh tactile frame before the stop
                                     ///< (frame periods, where the frame rate is below the tick rate)
  /// [s] after the arm state, how long Read polls the tactile link when no fresh frame is there yet
  /// (0: not at all; a lock-stepped simulator sends the tick's frame just before its state)
  double tactile_grace = 0.0;
  std::uint8_t stop_close_speed = 255;  ///< rSP of the stop's close when no request was written yet
  std::uint8_t stop_close_force = 255;  ///< rFR of the stop's close when no request was written yet
};

/// What the robot did on its own behalf (for the CLI's summary and tests).
struct HardwareRobotStats {
  std::uint64_t ticks = 0;                 ///< Reads that returned a state
  std::uint64_t arm_cycles = 0;            ///< state packages answered with a motion request (each UR cycle)
  std::uint64_t gripper_writes_sent = 0;
  std::uint64_t gripper_writes_withheld = 0;  ///< dry run: gripper requests not written
  bool arm_stopped = false;                ///< the stop's UrMotion::kStop went out on a working link (on a
                                           ///< failed one the link still tries, unconfirmed)
  bool gripper_closed = false;             ///< the stop wrote the close request
};

/// Safety mode name as the UR controller reports it (NORMAL, PROTECTIVE_STOP, ...).
const char* UrSafetyModeName(std::int32_t safety_mode) noexcept;

class HardwareRobot final : public RobotInterface {
 public:
  /// The links are owned; none is connected yet.
  HardwareRobot(std::unique_ptr<ArmLink> arm, std::unique_ptr<GripperLink> gripper,
                std::unique_ptr<TactileLink> tactile, const HardwareRobotConfig& config);
  ~HardwareRobot() override;

  /// The configured description; after Connect the grasp frame's z is the object's upright direction
  /// at the arm's actual start pose (the grasp axis and origin are the gripper's).
  RobotDescription Describe() const override { return config_.description; }
  /// Connects the three links (HardwareError on any), checks that the granted RTDE frequency is at
  /// least the tick rate and that the pads touch nothing (gOBJ: not stopped by contact), and captures
  /// the tactile baseline while the arm holds.
  void Connect() override;
  void Disconnect() noexcept override;
  IoStatus Read(Observation& obs) noexcept override;
  IoStatus Write(const Command& cmd) noexcept override;
  const char* failure_reason() const noexcept override { return reason_; }
  bool real_time() const noexcept override { return true; }

  const ClientLimits& limits() const { return limits_; }
  const HardwareRobotStats& stats() const { return stats_; }
  const ArmLink& arm() const { return *arm_; }
  /// The latest arm state read.
  const UrArmState& arm_state() const { return state_; }

 private:
  IoStatus Fail(const char* format, ...) noexcept __attribute__((format(printf, 2, 3)));
  /// Stops the arm and closes the gripper (as far as the links answer).
  void SafeStop() noexcept;
  bool SendServo(JointTargets target) noexcept;
  /// One UR cycle of the latest arm command: the servo's target, the joint targets or a hold.
  bool ArmCycle() noexcept;
  /// The arm's own stops in the latest state package (kOk while none).
  IoStatus CheckArmState() noexcept;
  void Fill(Observation& obs) const noexcept;
  /// The latest tactile frame into frame_, waiting up to tactile_grace for a fresh one.
  bool PollTactile(bool& fresh) noexcept;

  std::unique_ptr<ArmLink> arm_;
  std::unique_ptr<GripperLink> gripper_;
  std::unique_ptr<TactileLink> tactile_;
  HardwareRobotConfig config_;
  RobotDescription servo_description_;  // the description with the arm cycle = the RTDE cycle
  ToolRotationServo servo_;
  ClientLimits limits_;
  TactileBaseline baseline_;
  double period_ = 0.01;                // [s] of one RTDE cycle (the granted frequency)
  double tick_period_ = 0.01;           // [s] of one control tick
  std::int64_t tick_ = 0;               // the current tick's index (0 at Connect)
  ArmMode arm_mode_ = ArmMode::kHold;   // the latest command's arm part
  JointTargets joint_targets_{};        // [rad] its joint targets (kServoJoints)
  bool connected_ = false;
  bool first_read_ = true;
  IoStatus ended_ = IoStatus::kOk;
  char reason_[256] = "";
  UrArmState state_;
  double t0_ = 0.0;                     // [s] RTDE timestamp at the end of Connect
  Eigen::Matrix3d R_BT_start_ = Eigen::Matrix3d::Identity();
  RobotiqGripperStatus gripper_status_;
  TactileFrame frame_;
  bool fresh_ = false;
  int stale_tactile_ = 0;
  int stale_tactile_limit_ = 3;         // stale_tactile_ticks in ticks
  bool program_seen_running_ = false;
  RobotiqGripperRequest last_request_;
  bool have_request_ = false;
  HardwareRobotStats stats_;
};

}  // namespace slip::hw

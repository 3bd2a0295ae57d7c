#pragma once
// The Robotiq 2F-85 as its controller behaves: 0..255 registers for position, speed and force, a
// command latency, a finite, rate-limited finger motion and gripper-like status registers (gPO, gPR,
// gOBJ, gSTA, gGTO). Pure logic: it turns register writes and the measured finger state into a drive
// (the opening the finger servo should track and its per-finger force limit). The Bullet side owns
// the servo and the pads. No Bullet here.
//
// Registers (Robotiq 2F-85 manual; Modbus output bytes rPR, rSP, rFR; URCap POS, SPE, FOR):
// - position rPR 0..255: 0 = open, 255 = close fully. After self-calibration the encoder reads about
//   3 fully open (opening = stroke) and about 230 with the fingers touching (opening 0); the map is
//   linear, about 0.374 mm of opening per unit. Requests below 3 open fully; requests above 230 lie
//   past the touching point (255 is 25 units, about 9.4 mm, "inside"), so the drive keeps squeezing
//   until it is force-limited, like the real gripper closing on an object.
// - speed rSP 0..255: rate of change of the opening, 20..150 mm/s, linear.
// - force rFR 0..255: per-finger force limit, 20..235 N, linear.
// Status (Modbus input bytes; URCap STA, GTO, OBJ, PRE, POS): see RobotiqGripperStatus.

#include <array>
#include <cstddef>
#include <cstdint>

#include "engine/core/config_error.h"

#include "engine/core/robotiq_registers.h"

namespace slip {

/// Settings of the simulated 2F-85. Defaults are the real gripper's, with standard fingers.
struct RobotiqGripperConfig {
  double stroke = 0.085;           ///< [m] opening between the pads when fully open (encoder_open)
  double encoder_open = 3.0;       ///< [register units] position reading when fully open, 0..255
  double encoder_closed = 230.0;   ///< [register units] reading with the pads touching (opening 0), > encoder_open
  double min_speed = 0.020;        ///< [m/s] opening rate at speed register 0, > 0
  double max_speed = 0.150;        ///< [m/s] opening rate at speed register 255, >= min_speed
  double min_force = 20.0;         ///< [N] per-finger force limit at force register 0, >= 0
  double max_force = 235.0;        ///< [N] per-finger force limit at force register 255, >= min_force
  double latency = 0.008;          ///< [s] from a register write to its effect (commands wait in a delay line)
  double position_tolerance = 0.0005;  ///< [m] measured opening this close to the target counts as arrived
  double detect_force_fraction = 0.9;  ///< [-] measured force >= this * force limit counts as pushing, (0, 1]
  double stall_speed = 0.002;      ///< [m/s] |d opening / dt| at or below this counts as stopped
  double detect_time = 0.002;      ///< [s] how long a stall must last before an object is reported
  double object_lost_distance = 0.002;  ///< [m] moving this far past the stop point clears the detection
};

/// Checks the ranges documented in RobotiqGripperConfig; throws ConfigError naming `site` (file, line,
/// element of the scene that set them; may be left empty) and the offending field.
void ValidateRobotiqGripperConfig(const RobotiqGripperConfig& config, const ErrorSite& site = {});

/// Opening [m] for a (possibly fractional) position register value, linear through
/// (encoder_open, stroke) and (encoder_closed, 0), not clamped: < 0 past the touching point.
double RobotiqOpeningForRegister(const RobotiqGripperConfig& config, double position);
/// Inverse of RobotiqOpeningForRegister: register value (fractional, unclamped) for an opening [m].
double RobotiqRegisterForOpening(const RobotiqGripperConfig& config, double opening);
/// Target opening [m] of a position request: RobotiqOpeningForRegister clamped to at most the stroke
/// (the fingers cannot open wider); 255 gives about -9.4 mm (close fully, force-limited).
double RobotiqTargetOpening(const RobotiqGripperConfig& config, std::uint8_t position);
/// gPO for a measured opening [m]: the inverse map rounded to the nearest unit and clamped to 0..255.
std::uint8_t RobotiqPositionForOpening(const RobotiqGripperConfig& config, double opening);
/// Opening per position unit [m] (stroke / (encoder_closed - encoder_open), 0.374 mm by default).
double RobotiqOpeningPerUnit(const RobotiqGripperConfig& config);
/// Opening rate [m/s] of a speed register value (min_speed at 0 .. max_speed at 255).
double RobotiqSpeedForRegister(const RobotiqGripperConfig& config, std::uint8_t speed);
/// Per-finger force limit [N] of a force register value (min_force at 0 .. max_force at 255).
double RobotiqForceForRegister(const RobotiqGripperConfig& config, std::uint8_t force);

/// What the finger servo should do during the next physics step.
struct GripperDrive {
  double target_opening = 0.0;  ///< [m] opening between the pads to track; < 0 means "squeeze past touching"
  double max_force = 0.0;       ///< [N] per-finger force limit of the servo
};

/// The simulated 2F-85 controller. Settings -> object: construct from a validated config, Reset(),
/// then per physics step Step(); register writes go through Command().
///
/// Motion: the drive's target opening (the "reference") moves toward the target of the request in
/// effect at the speed register's rate and arrives exactly. When a new request takes effect while the
/// reference has run past the measured opening against an object (e.g. 255 was requested and the
/// fingers stopped on the object), the reference restarts from the measured opening, as the real
/// gripper starts every move from where its fingers are. So after a full grasp, commanding
/// gPO_at_contact - n moves the target, at the commanded speed, to n * 0.374 mm wider than the
/// opening of gPO_at_contact (the measured one to within half a unit); with compliant pads (on the
/// Bullet side) the normal force then drops gradually with n. measured_opening and target_opening
/// must therefore be the same coordinate (the distance the finger servo controls).
///
/// Object detection (gOBJ): 2 when the measured opening stays wider than the target (by more than
/// position_tolerance) while the reference is narrower than the fingers (the drive pushes them closed),
/// with the measured force at detect_force_fraction of the limit and the fingers stopped
/// (|d opening/dt| <= stall_speed) for detect_time; 1 likewise while opening (narrower than the
/// target, reference wider than the fingers); latched until a new request takes effect or the
/// fingers move object_lost_distance past the stop point toward the target. 3 once the reference has
/// arrived and the measured opening is within position_tolerance of the target (for requests past the
/// touching point: of 0). 0 otherwise.
///
/// Step is noexcept and allocation-free; commands wait in a fixed-size delay line.
class RobotiqGripperModel {
 public:
  /// Validates the config (throws ConfigError) and resets to fully open.
  explicit RobotiqGripperModel(const RobotiqGripperConfig& config = RobotiqGripperConfig{});

  /// Fully open, no go-to active, empty delay line.
  void Reset();
  /// Like Reset() with the fingers at `opening` [m] (clamped to 0..stroke); the drive holds it at the
  /// force of register 0.
  void Reset(double opening);

  /// Register write at time t [s] (position rPR, speed rSP, force rFR; also sets rGTO = 1). Takes
  /// effect at the first Step whose start time is >= t + latency; writes take effect in the order
  /// given. Returns false (and ignores the write) if the delay line is full or t is not finite.
  bool Command(std::uint8_t position, std::uint8_t speed, std::uint8_t force, double t) noexcept;

  /// Force-controlled mode for experiments and validation (not a real register): from the next Step
  /// the drive holds `newtons_per_finger` [N] of normal force: target opening = fully closed (that of
  /// position 255), max_force = the given force (negative or NaN -> 0; not limited to the register
  /// range). Bypasses the latency and discards pending writes; gPR reads 255, gGTO 1. A later
  /// Command() ends it when it takes effect.
  void CommandForce(double newtons_per_finger) noexcept;

  /// Advances from t [s] to t + dt [s] (dt > 0; dt <= 0 only updates the status): applies the writes
  /// that are due, moves the reference, updates the status registers from `measured_opening` [m]
  /// (actual distance between the pads) and `measured_force` [N] (normal force on one finger), and
  /// returns the drive for this step.
  GripperDrive Step(double t, double dt, double measured_opening, double measured_force) noexcept;

  /// Status registers after the last Step (or Reset).
  const RobotiqGripperStatus& status() const { return status_; }
  /// gOBJ as an enum.
  GripperObjectStatus object_status() const { return static_cast<GripperObjectStatus>(status_.g_obj); }
  /// True while gOBJ is 1 or 2 (the fingers stopped on an object).
  bool ObjectDetected() const;
  /// The drive returned by the last Step (after Reset: hold the reset opening).
  const GripperDrive& drive() const { return drive_; }
  /// [m] target opening of the request in effect (the reference moves toward it).
  double request_target_opening() const { return target_; }
  /// True while CommandForce is in effect.
  bool force_mode() const { return force_mode_; }
  /// Writes waiting in the delay line.
  std::size_t pending_commands() const { return pending_count_; }
  const RobotiqGripperConfig& config() const { return config_; }

  /// Capacity of the delay line (writes issued within one latency).
  static constexpr std::size_t kMaxPending = 64;

 private:
  struct PendingCommand {
    double due = 0.0;  // [s] time at which it takes effect
    std::uint8_t position = 0, speed = 0, force = 0;
  };

  void Latch(const PendingCommand& cmd, double measured_opening) noexcept;
  void UpdateObjectStatus(double dt, double measured_opening, double measured_force) noexcept;

  RobotiqGripperConfig config_;
  RobotiqGripperStatus status_;
  GripperDrive drive_;

  // delay line (ring buffer)
  std::array<PendingCommand, kMaxPending> pending_{};
  std::size_t pending_head_ = 0, pending_count_ = 0;

  // request in effect
  double target_ = 0.0;       // [m] target opening of the request
  double speed_ = 0.0;        // [m/s] opening rate
  double force_limit_ = 0.0;  // [N] per finger
  bool force_mode_ = false;

  // motion and detection state
  double reference_ = 0.0;          // [m] commanded opening (the drive's target)
  double previous_measured_ = 0.0;  // [m]
  bool has_previous_ = false;
  double stall_timer_ = 0.0;        // [s]
  bool object_latched_ = false;
  double stop_opening_ = 0.0;       // [m] measured opening where the object stopped the fingers
};

}  // namespace slip

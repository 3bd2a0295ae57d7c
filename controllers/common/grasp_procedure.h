#pragma once
// The paper's grasp procedure (README "The paper's numbers"), written once, as a reusable state
// machine for controllers:
// full grasp (255/255/255), wait for the person to let go, open n units from where the fingers
// stopped (gPO), validate, give the initial slope with the wrist, then hand over to the
// controller's own logic (a stopper, a keep-orientation loop, ...). Observation-only: gripper
// registers, tactile frames and the tool rotation, no ground truth. Step never allocates.

#include <cstdint>

#include "engine/core/command.h"
#include "engine/core/controller_params.h"
#include "engine/core/controller_phase.h"
#include "engine/core/observation.h"

namespace slip {

struct GraspProcedureConfig {
  std::uint8_t grasp_position = 255;   ///< full grasp: rPR, rSP, rFR
  std::uint8_t grasp_speed = 255;
  std::uint8_t grasp_force = 255;
  double release_wait = 0.5;           ///< [s] after gOBJ reports the object until the opening
                                       ///< (the person lets go; SimRobot does so after 0.3 s)
  int open_units = 9;                  ///< n: units opened from gPO after the full grasp (0..255)
  std::uint8_t open_speed = 0;         ///< rSP of the opening move
  double settle = 0.3;                 ///< [s] after the opening command before validating
  int validation_frames = 5;           ///< consecutive fresh frames the validation must accept
  double validation_timeout = 2.0;     ///< [s] without a valid streak: the procedure aborts
  double slope = 10.0 * M_PI / 180.0;  ///< [rad] initial slope of the wrist (tool rotation)
  /// Hand over once the wrist has reached the slope (|tool rotation - slope| <= 0.5 deg, at most 1 s),
  /// as the paper's sequence and its training data (which start after the slope) have it; false:
  /// hand over when the slope is commanded.
  bool hand_over_after_slope = true;
  double grasp_timeout = 2.0;          ///< [s] without gOBJ = 2 after the grasp command: abort

  /// Reads `open_units`, `slope_deg`, `release_wait_s`, `settle_s`, `validation_frames`,
  /// `validation_timeout_s`, `hand_over_after_slope` (defaults above; the scene offers open_units and
  /// slope_deg).
  static GraspProcedureConfig FromParams(const ControllerParams& params);
};

enum class GraspPhase : std::uint8_t {
  kGrasp,      ///< full grasp commanded, waiting for gOBJ = 2
  kRelease,    ///< holding the full grasp while the person lets go
  kOpen,       ///< opening n units, settling
  kValidate,   ///< counting consecutive valid frames
  kSlope,      ///< slope commanded, the wrist turning to it
  kSlip,       ///< slope commanded: the controller's own logic runs (the procedure holds)
  kDone,       ///< the controller finished (e.g. it closed the gripper)
  kAborted,    ///< grasp or validation failed: holds
};

/// The telemetry phase of a procedure phase (kDone reads kStopped).
ControllerPhase TelemetryPhase(GraspPhase phase) noexcept;

/// Both pads feel the object: the sum of each pad's counts minus its baseline exceeds `counts`
/// (signed, so taxel noise averages out: 100 counts/N, sigma 5 per taxel -> about 26 per pad).
bool BothPadsTouch(const Observation& obs, double counts) noexcept;

class GraspProcedure {
 public:
  void Reset(const GraspProcedureConfig& config, const Observation& first);
  /// One tick. `frame_valid`: the controller's validation verdict on this tick's frame (only
  /// counted on fresh frames in the validation phase). Returns the procedure's command; in kSlip
  /// and later the procedure holds and the controller decides.
  Command Step(const Observation& obs, bool frame_valid) noexcept;
  /// Ends the procedure with a full close of the gripper (the stop); returns the command.
  Command Close(const Observation& obs, std::uint8_t speed, std::uint8_t force) noexcept;

  GraspPhase phase() const { return phase_; }
  ControllerPhase telemetry_phase() const { return TelemetryPhase(phase_); }
  bool slipping() const { return phase_ == GraspPhase::kSlip; }
  /// [s] robot time the slope was commanded; -1 before.
  double slope_time() const { return slope_time_; }
  /// gPO after the full grasp, and the opening written (gPO - n).
  std::uint8_t grasp_position() const { return grasp_position_; }
  std::uint8_t open_position() const { return open_position_; }
  const GraspProcedureConfig& config() const { return config_; }

 private:
  GraspProcedureConfig config_;
  GraspPhase phase_ = GraspPhase::kGrasp;
  bool commanded_ = false;           // the current phase's command was written
  double phase_start_ = 0.0;         // [s]
  int valid_streak_ = 0;
  double slope_time_ = -1.0;
  std::uint8_t grasp_position_ = 0, open_position_ = 0;
};

}  // namespace slip

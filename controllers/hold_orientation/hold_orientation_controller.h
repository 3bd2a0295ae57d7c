#pragma once
// Dynamic experiment (a) of the paper (Fig. 4, top): the wrist turns about the grasp axis while the
// grip is loosened and tightened so that slip keeps the object at a constant orientation in the world.
//
// After the grasp procedure and the 10 deg initial slope the object slips until its estimated world
// tilt reaches `hold_tilt`; a few units tighter catch it there (its momentum would otherwise carry it
// past), and the orientation it settles at is the one to keep (phi0). Then the tool turns steadily by `turn` in the direction that makes
// the in-hand angle grow (back against the slip, so the DPM stays inside its training range) and a PI
// law on the gripper position register, around the grid-searched opening, holds the estimated world
// tilt (DPM in-hand angle + tool rotation from the TCP pose) at phi0: the object falling ahead ->
// tighten; the gripper dragging it along -> loosen. Then the grip closes and the tool stops.

#include <memory>

#include "controllers/common/grasp_procedure.h"
#include "controllers/dynamic_common/in_hand_estimator.h"
#include "engine/core/controller.h"

namespace slip {

struct HoldOrientationConfig {
  InHandEstimatorConfig estimator;
  GraspProcedureConfig grasp;               // open_units, slope_deg (10 deg), ...
  double validation = 80.0 * M_PI / 180.0;   // [rad] in-hand estimates below it validate (the DPM's 90 deg)
  double hold_tilt = 30.0 * M_PI / 180.0;    // [rad] phi0: the world tilt to keep
  double turn = 92.0 * M_PI / 180.0;         // [rad] how far the wrist turns while holding
  double turn_rate = 20.0 * M_PI / 180.0;    // [rad/s] nominal wrist rate
  double rate_gain = 3.0;                    // [1/s] wrist rate added per radian of world-tilt error
  double max_turn_rate = 45.0 * M_PI / 180.0;  // [rad/s]
  double catch_after = 0.3;                  // [s] after the slope: the DPM misreads its transient
  int catch_units = 3;                       // [units] tighter than the opening to catch the object at phi0
  int hold_start_units = 2;                  // [units] the integral's start above the opening
  double catch_time = 0.3;                   // [s] it settles before the wrist turns
  double kp = 0.3;                           // [units/deg] of world-tilt error
  double ki = 1.5;                           // [units/(deg s)]
  double deadband = 0.0;                     // [rad] errors within it count as zero (DPM noise)
  double error_limit = 6.0 * M_PI / 180.0;   // [rad] errors are clipped to +-this (the DPM's outliers)
  int tighten_units = 3;                     // [units] the law stays within opening - loosen .. + tighten;
                                             // by default catch_units: a grip that stops the falling
                                             // object also holds it, and a firmer one (+4 on Training B:
                                             // 36 N against its 3.6 N) presses images the DPM never saw
  int loosen_units = 1;                      // (a few units looser and the pads lose the object)
  double trust_max = 85.0 * M_PI / 180.0;    // [rad] in-hand estimates above it are not trusted to loosen
                                             // (the DPM underreads past ~95 deg, which would loosen more)
  double final_hold = 0.5;                   // [s] closed after the turn before "done"
};

/// Reads hold_tilt_deg, turn_deg, turn_rate_deg_s, rate_gain_per_s, max_turn_rate_deg_s, catch_after_s, catch_units, catch_s, kp_units_per_deg,
/// ki_units_per_deg_s, deadband_deg, error_limit_deg, hold_start_units, tighten_units, loosen_units, trust_max_deg, final_hold_s, validation_deg, the estimator's and
/// the grasp procedure's keys.
HoldOrientationConfig HoldOrientationFromParams(const ControllerParams& params);

class HoldOrientationController final : public Controller {
 public:
  explicit HoldOrientationController(const HoldOrientationConfig& config);
  ControllerInfo Info() const override;
  void Reset(const RobotDescription& robot, const Observation& first) override;
  Command Step(const Observation& obs) noexcept override;

 private:
  enum class Stage : std::uint8_t { kGrasp, kApproach, kCatch, kHold, kLock, kDone };
  Command Regulate(const Observation& obs) noexcept;
  double WorldTilt(const Observation& obs, double in_hand) const noexcept;

  HoldOrientationConfig config_;
  InHandEstimator estimator_;
  GraspProcedure grasp_;
  Stage stage_ = Stage::kGrasp;
  double since_ = 0.0;               // [s] start of the current stage
  double tool_start_ = 0.0;          // [rad] tool rotation when the hold began
  double tool_command_ = 0.0;        // [rad] latest commanded tool rotation
  double turned_ = 0.0;              // [rad] turned since the hold began
  double rate_ = 0.0;                // [rad/s] current wrist rate
  double integral_ = 0.0;            // [deg s] of world-tilt error
  double setpoint_ = 0.0;            // [rad] phi0: the world tilt kept
  int position_ = 0;                 // latest written gripper position register
};

/// The registry's factory: reads the parameters above (estimator=oracle makes an oracle baseline).
std::unique_ptr<Controller> MakeHoldOrientation(const ControllerParams& params);

}  // namespace slip

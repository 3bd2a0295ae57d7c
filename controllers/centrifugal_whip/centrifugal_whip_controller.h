#pragma once
// Dynamic experiment (b) of the paper (Fig. 4, bottom): a fast arm motion turns the loosely held object
// in the grasp to a target angle by inertial forces, with no rotation of the gripper about the grasp axis.
//
// After the grasp procedure (no initial slope: the object stays upright) the base joint swings fast
// (servoj within the UR's speed and acceleration limits, the speed ramped up gently). Its centripetal acceleration points from the tool
// to the base axis, so the inertial (centrifugal) load pushes the object's centre of mass out in front
// of the fingertips: the positive slip direction of the rig (the start of a positive swing helps: the
// tangential acceleration has a component toward the base). Gravity joins in once the object tilts
// and keeps it turning after the swing.
// When the DPM predicts the target at its decision step the gripper closes with full force, and the
// arm brakes at its acceleration limit. The wrist joints never move.

#include <array>
#include <memory>

#include "controllers/common/grasp_procedure.h"
#include "controllers/dynamic_common/in_hand_estimator.h"
#include "engine/core/controller.h"

namespace slip {

struct CentrifugalWhipConfig {
  InHandEstimatorConfig estimator;
  GraspProcedureConfig grasp;             // open_units, ...; no initial slope (slope_deg 0)
  double validation = 80.0 * M_PI / 180.0;  // [rad] in-hand estimates below it validate (the DPM's 90 deg)
  double target = 90.0 * M_PI / 180.0;    // [rad] in-hand angle to stop at (= world tilt: no wrist turn)
  int joint = 0;                          // the swinging joint (0 = base)
  double swing = 540.0 * M_PI / 180.0;    // [rad] how far it swings at most (then the arm stays there)
  double speed = M_PI;                    // [rad/s] swing speed (UR5 limit: 180 deg/s)
  double ramp_acceleration = M_PI;        // [rad/s^2] gentle speed-up: the tangential acceleration
                                          // points along the grasp axis (into a pad), the centripetal
                                          // one (speed^2 r) turns the object
  double coast_timeout = 5.0;             // [s] after the swing without reaching the target: close anyway
  int extra_grip_units = 0;               // grip this many units tighter than the grid-searched opening
};

/// Reads target_deg, joint, swing_deg, speed_deg_s, ramp_acceleration_deg_s2,
/// coast_timeout_s, extra_grip_units, the estimator's and the grasp's.
CentrifugalWhipConfig CentrifugalWhipFromParams(const ControllerParams& params);

class CentrifugalWhipController final : public Controller {
 public:
  explicit CentrifugalWhipController(const CentrifugalWhipConfig& config);
  ControllerInfo Info() const override;
  void Reset(const RobotDescription& robot, const Observation& first) override;
  Command Step(const Observation& obs) noexcept override;

 private:
  enum class Stage : std::uint8_t { kGrasp, kWhip, kCoast, kStopped, kMissed };
  Command Brake(const Observation& obs) noexcept;
  double SwingProfile(double t) const noexcept;  // [rad] |target - start| at t [s] into the whip

  CentrifugalWhipConfig config_;
  InHandEstimator estimator_;
  GraspProcedure grasp_;
  RobotDescription robot_;
  Stage stage_ = Stage::kGrasp;
  std::array<double, kArmJoints> start_{};   // [rad] joints when the whip began
  std::array<double, kArmJoints> hold_{};    // [rad] where the arm brakes to
  bool braking_ = false;
  double coast_start_ = 0.0;                 // [s] the swing ended
  double whip_start_ = 0.0;                  // [s] the swing began
};

/// The registry's factory: reads the parameters above (estimator=oracle makes an oracle baseline).
std::unique_ptr<Controller> MakeCentrifugalWhip(const ControllerParams& params);

}  // namespace slip

#pragma once
// Dynamic experiment (b) of the paper (Fig. 4, bottom): a fast arm motion turns the loosely held object
// in the grasp to a target angle by inertial forces, with no rotation of the gripper about the grasp axis.
//
// After the grasp procedure (no initial slope: the object stays upright) the base joint swings fast
// (servoj at the UR's speed and acceleration limits). Its centripetal acceleration points from the tool
// to the base axis, so the inertial (centrifugal) load pushes the object's centre of mass out in front
// of the fingertips: the positive slip direction of the rig. Gravity joins in once the object tilts.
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
  double swing = 300.0 * M_PI / 180.0;    // [rad] how far it swings at most
  int extra_grip_units = 0;               // grip this many units tighter than the grid-searched opening
};

/// Reads target_deg, joint, swing_deg, extra_grip_units, the estimator's and the grasp's.
CentrifugalWhipConfig CentrifugalWhipFromParams(const ControllerParams& params);

class CentrifugalWhipController final : public Controller {
 public:
  explicit CentrifugalWhipController(const CentrifugalWhipConfig& config);
  ControllerInfo Info() const override;
  void Reset(const RobotDescription& robot, const Observation& first) override;
  Command Step(const Observation& obs) noexcept override;

 private:
  enum class Stage : std::uint8_t { kGrasp, kWhip, kStopped, kMissed };
  Command Brake(const Observation& obs) noexcept;

  CentrifugalWhipConfig config_;
  InHandEstimator estimator_;
  GraspProcedure grasp_;
  RobotDescription robot_;
  Stage stage_ = Stage::kGrasp;
  std::array<double, kArmJoints> start_{};   // [rad] joints when the whip began
  std::array<double, kArmJoints> hold_{};    // [rad] where the arm brakes to
  bool braking_ = false;
};

/// The registry's factory: reads the parameters above (estimator=oracle makes an oracle baseline).
std::unique_ptr<Controller> MakeCentrifugalWhip(const ControllerParams& params);

}  // namespace slip

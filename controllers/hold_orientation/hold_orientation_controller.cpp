#include "controllers/hold_orientation/hold_orientation_controller.h"

#include <algorithm>
#include <cmath>

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRateHz = 100.0;  // [Hz] control rate

}  // namespace

HoldOrientationConfig HoldOrientationFromParams(const ControllerParams& p) {
  HoldOrientationConfig c;
  c.estimator = InHandEstimatorFromParams(p, "hold_orientation");
  c.grasp = GraspProcedureConfig::FromParams(p);
  c.validation = p.Number("validation_deg", 90.0, 0.0, 180.0) * kDeg - c.estimator.convention_slope;
  c.hold_tilt = p.Number("hold_tilt_deg", c.hold_tilt / kDeg, 5.0, 120.0) * kDeg;
  c.turn = p.Number("turn_deg", c.turn / kDeg, 0.0, 170.0) * kDeg;
  c.turn_rate = p.Number("turn_rate_deg_s", c.turn_rate / kDeg, 1.0, 57.0) * kDeg;
  c.catch_after = p.Number("catch_after_s", c.catch_after, 0.0, 5.0);
  c.catch_units = p.Integer("catch_units", c.catch_units, 0, 20);
  c.hold_start_units = p.Integer("hold_start_units", c.hold_start_units, -10, 20);
  c.catch_time = p.Number("catch_s", c.catch_time, 0.0, 5.0);
  c.kp = p.Number("kp_units_per_deg", c.kp, 0.0, 20.0);
  c.ki = p.Number("ki_units_per_deg_s", c.ki, 0.0, 100.0);
  c.deadband = p.Number("deadband_deg", c.deadband / kDeg, 0.0, 30.0) * kDeg;
  c.error_limit = p.Number("error_limit_deg", c.error_limit / kDeg, 0.1, 90.0) * kDeg;
  c.tighten_units = p.Integer("tighten_units", c.catch_units, 0, 60);
  c.loosen_units = p.Integer("loosen_units", c.loosen_units, 0, 60);
  c.trust_max = p.Number("trust_max_deg", c.trust_max / kDeg, 0.0, 180.0) * kDeg;
  c.rate_gain = p.Number("rate_gain_per_s", c.rate_gain, 0.0, 100.0);
  c.max_turn_rate = p.Number("max_turn_rate_deg_s", c.max_turn_rate / kDeg, 1.0, 57.0) * kDeg;
  c.final_hold = p.Number("final_hold_s", c.final_hold, 0.0, 10.0);
  return c;
}

HoldOrientationController::HoldOrientationController(const HoldOrientationConfig& config)
    : config_(config), estimator_(config.estimator) {}

ControllerInfo HoldOrientationController::Info() const { return {"hold_orientation", kRateHz, config_.estimator.oracle}; }

void HoldOrientationController::Reset(const RobotDescription&, const Observation& first) {
  estimator_.Reset(first);
  grasp_.Reset(config_.grasp, first);
  stage_ = Stage::kGrasp;
  since_ = first.time;
  tool_start_ = tool_command_ = turned_ = rate_ = 0.0;
  integral_ = setpoint_ = 0.0;
  position_ = 0;
  telemetry_ = ControllerTelemetry{};
  telemetry_.phase = grasp_.telemetry_phase();
  telemetry_.target = config_.hold_tilt;
}

double HoldOrientationController::WorldTilt(const Observation& obs, double in_hand) const noexcept {
  // world tilt about the grasp axis = in-hand angle + the tool's rotation (RTDE TCP pose)
  return in_hand + obs.tool_rotation;
}

Command HoldOrientationController::Regulate(const Observation& obs) noexcept {
  const double dt = 1.0 / kRateHz;
  // predicted world tilt at the decision step: the DPM's in-hand angle ahead + where the tool will be
  const double ahead = (estimator_.config().lookahead + 1) * estimator_.step_period();
  const double tool_ahead = obs.tool_rotation - (turned_ < config_.turn ? rate_ * ahead : 0.0);
  const double raw = estimator_.Ahead() + tool_ahead - setpoint_;  // [rad], + = ahead
  const double clipped = std::min(config_.error_limit, std::max(0.0, std::abs(raw) - config_.deadband));
  const double error = std::copysign(clipped, raw) / kDeg;  // [deg]
  // the wrist turns against the slip direction; faster when the object runs ahead (more slip in the
  // grasp, more of the rubber's rate-dependent friction holds it back), slower down to a stop when
  // the gripper drags it along
  rate_ = std::clamp(config_.turn_rate + config_.rate_gain * error * kDeg, 0.0, config_.max_turn_rate);
  turned_ = std::min(config_.turn, turned_ + rate_ * dt);
  tool_command_ = tool_start_ - turned_;
  const int open = grasp_.open_position();
  // past the range the DPM reads well the grip stays at least at the opening (its passive hold)
  const int lo = std::max(0, open - (estimator_.Current() < config_.trust_max ? config_.loosen_units : 0));
  const int hi = std::min<int>(grasp_.grasp_position(), open + config_.tighten_units);
  const double unclamped = open + config_.kp * error + config_.ki * (integral_ + error * dt);
  // anti-windup: integrate only while the register is not pinned at a limit in the error's direction
  if ((unclamped < hi || error < 0.0) && (unclamped > lo || error > 0.0)) integral_ += error * dt;
  const int position = std::clamp(static_cast<int>(std::lround(open + config_.kp * error + config_.ki * integral_)), lo, hi);
  Command c;
  c.arm_mode = ArmMode::kToolRotation;
  c.tool_rotation = tool_command_;
  if (position != position_) {
    position_ = position;
    c.gripper_write = true;
    c.gripper_position = static_cast<std::uint8_t>(position);
    c.gripper_speed = 0;
    c.gripper_force = 255;
  }
  if (turned_ >= config_.turn && obs.tool_rotation <= tool_start_ - config_.turn + 0.5 * kDeg) {
    // turned all the way: close on the object and stop
    stage_ = Stage::kLock;
    since_ = obs.time;
    c.gripper_write = true;
    c.gripper_position = 255;
    c.gripper_speed = 255;
    c.gripper_force = 255;
  }
  return c;
}

Command HoldOrientationController::Step(const Observation& obs) noexcept {
  estimator_.Update(obs);
  estimator_.PublishTo(telemetry_, obs.tool_rotation);  // the world tilt, as WorldTilt
  Command c;
  switch (stage_) {
    case Stage::kGrasp:
      // the paper's procedure; its initial slope starts the slip
      c = grasp_.Step(obs, estimator_.Ready() && estimator_.Current() < config_.validation);
      telemetry_.phase = grasp_.telemetry_phase();
      if (grasp_.slipping()) {
        estimator_.LockForceReference();  // validated at the opening: the grip the DPM was trained at
        stage_ = Stage::kApproach;
        since_ = obs.time;
        tool_command_ = config_.grasp.slope;
      }
      break;
    case Stage::kApproach: {
      c.arm_mode = ArmMode::kToolRotation;
      c.tool_rotation = tool_command_;
      // catch the object when it is predicted to reach the tilt to hold at the decision step
      if (obs.time - since_ >= config_.catch_after && estimator_.Ready() &&
          WorldTilt(obs, estimator_.Ahead()) >= config_.hold_tilt) {
        stage_ = Stage::kCatch;
        since_ = obs.time;
        position_ = std::min<int>(grasp_.grasp_position(), grasp_.open_position() + config_.catch_units);
        c.gripper_write = true;
        c.gripper_position = static_cast<std::uint8_t>(position_);
        c.gripper_speed = 0;
        c.gripper_force = 255;
      }
      break;
    }
    case Stage::kCatch:
      c.arm_mode = ArmMode::kToolRotation;
      c.tool_rotation = tool_command_;
      if (obs.time - since_ + 1e-9 >= config_.catch_time) {
        // keep the orientation it settled at; the integral starts at the catching grip
        stage_ = Stage::kHold;
        since_ = obs.time;
        tool_start_ = tool_command_;
        turned_ = 0.0;
        rate_ = config_.turn_rate;
        setpoint_ = WorldTilt(obs, estimator_.Current());
        telemetry_.target = setpoint_;
        integral_ = config_.ki > 0.0 ? config_.hold_start_units / config_.ki : 0.0;
        c = Regulate(obs);
      }
      break;
    case Stage::kHold:
      c = Regulate(obs);
      break;
    case Stage::kLock:
      c.arm_mode = ArmMode::kToolRotation;
      c.tool_rotation = tool_command_;
      if (obs.time - since_ >= config_.final_hold) stage_ = Stage::kDone;
      break;
    case Stage::kDone:
      c.arm_mode = ArmMode::kToolRotation;
      c.tool_rotation = tool_command_;
      break;
  }
  static constexpr ControllerPhase kPhases[] = {ControllerPhase::kNone, ControllerPhase::kApproach,
                                                ControllerPhase::kCatch, ControllerPhase::kHold,
                                                ControllerPhase::kLock, ControllerPhase::kDone};
  if (stage_ != Stage::kGrasp) telemetry_.phase = kPhases[static_cast<int>(stage_)];
  return c;
}

std::unique_ptr<Controller> MakeHoldOrientation(const ControllerParams& params) {
  return std::make_unique<HoldOrientationController>(HoldOrientationFromParams(params));
}

}  // namespace slip

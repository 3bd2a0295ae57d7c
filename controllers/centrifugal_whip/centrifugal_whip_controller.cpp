#include "controllers/centrifugal_whip/centrifugal_whip_controller.h"

#include <algorithm>
#include <cmath>

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

}  // namespace

CentrifugalWhipConfig CentrifugalWhipFromParams(const ControllerParams& p) {
  CentrifugalWhipConfig c;
  c.estimator = InHandEstimatorFromParams(p, "centrifugal_whip");
  c.grasp = GraspProcedureConfig::FromParams(p);
  c.grasp.slope = 0.0;  // no initial slope (a scene's slope_deg is ignored): the arm's motion starts the slip
  c.validation = p.Number("validation_deg", 90.0, 0.0, 180.0) * kDeg - c.estimator.convention_slope;
  c.target = p.Number("target_deg", c.target / kDeg, 10.0, 170.0) * kDeg;
  c.joint = p.Integer("joint", c.joint, 0, 2);
  c.swing = p.Number("swing_deg", c.swing / kDeg, -700.0, 700.0) * kDeg;
  c.speed = p.Number("speed_deg_s", c.speed / kDeg, 1.0, 180.0) * kDeg;
  c.ramp_acceleration = p.Number("ramp_acceleration_deg_s2", c.ramp_acceleration / kDeg, 1.0, 800.0) * kDeg;
  c.coast_timeout = p.Number("coast_timeout_s", c.coast_timeout, 0.0, 60.0);
  c.extra_grip_units = p.Integer("extra_grip_units", c.extra_grip_units, -10, 10);
  c.grasp.open_units = std::max(0, c.grasp.open_units - c.extra_grip_units);
  return c;
}

CentrifugalWhipController::CentrifugalWhipController(const CentrifugalWhipConfig& config)
    : config_(config), estimator_(config.estimator) {}

ControllerInfo CentrifugalWhipController::Info() const { return {"centrifugal_whip", 100.0, config_.estimator.oracle}; }

void CentrifugalWhipController::Reset(const RobotDescription& robot, const Observation& first) {
  robot_ = robot;
  estimator_.Reset(first);
  grasp_.Reset(config_.grasp, first);
  stage_ = Stage::kGrasp;
  start_ = hold_ = first.joint_positions;
  braking_ = false;
  telemetry_ = ControllerTelemetry{};
  telemetry_.phase = grasp_.telemetry_phase();
  telemetry_.target = config_.target;
}

double CentrifugalWhipController::SwingProfile(double t) const noexcept {
  // the swing's reference: speed ramps up at `ramp_acceleration` to `speed`; the servo target leads it
  // by the servo's braking distance v^2 / (2 a) so the servo runs at the reference speed
  // at the servo's own limits: the target at the swing's end (the servo's trapezoid, no streaming)
  if (config_.ramp_acceleration >= robot_.joint_acceleration_limit && config_.speed >= robot_.joint_speed_limit)
    return std::abs(config_.swing);
  const double a = config_.ramp_acceleration, v_max = config_.speed;
  const double t_ramp = v_max / a;
  const double v = std::min(v_max, a * t);
  const double p = t < t_ramp ? 0.5 * a * t * t : 0.5 * a * t_ramp * t_ramp + v_max * (t - t_ramp);
  const double lead = v * v / (2.0 * robot_.joint_acceleration_limit) + 0.5 * kDeg;
  return std::min(std::abs(config_.swing), p + lead);
}

Command CentrifugalWhipController::Brake(const Observation& obs) noexcept {
  // stop where the servo's acceleration limit can: q + v |v| / (2 a), once, then hold there
  if (!braking_) {
    braking_ = true;
    hold_ = obs.joint_positions;
    const double a = robot_.joint_acceleration_limit;
    for (int j = 0; j < kArmJoints; ++j) hold_[j] += obs.joint_velocities[j] * std::abs(obs.joint_velocities[j]) / (2.0 * a);
  }
  Command c;
  c.arm_mode = ArmMode::kServoJoints;
  c.joint_targets = hold_;
  return c;
}

Command CentrifugalWhipController::Step(const Observation& obs) noexcept {
  estimator_.Update(obs);
  estimator_.PublishTo(telemetry_, obs.tool_rotation);
  Command c;
  switch (stage_) {
    case Stage::kGrasp:
      c = grasp_.Step(obs, estimator_.Ready() && estimator_.Current() < config_.validation);
      telemetry_.phase = grasp_.telemetry_phase();
      if (grasp_.slipping()) {
        estimator_.LockForceReference();  // validated at the opening: the grip the DPM was trained at
        stage_ = Stage::kWhip;
        start_ = obs.joint_positions;
        whip_start_ = obs.time;
      }
      break;
    case Stage::kWhip:
    case Stage::kCoast: {
      // the swinging joint runs to its end at the servo's speed and acceleration limits and stays there
      telemetry_.phase = stage_ == Stage::kWhip ? ControllerPhase::kWhip : ControllerPhase::kCoast;
      c.arm_mode = ArmMode::kServoJoints;
      c.joint_targets = start_;
      c.joint_targets[config_.joint] = start_[config_.joint] + std::copysign(SwingProfile(obs.time - whip_start_), config_.swing);
      if (stage_ == Stage::kWhip && std::abs(obs.joint_positions[config_.joint] - start_[config_.joint] - config_.swing) < 0.5 * kDeg) {
        stage_ = Stage::kCoast;
        coast_start_ = obs.time;
      }
      const bool reached = estimator_.Ready() && estimator_.Ahead() >= config_.target;
      const bool timed_out = stage_ == Stage::kCoast && obs.time - coast_start_ > config_.coast_timeout;
      if (reached || timed_out) {
        // close with full force and brake
        stage_ = reached ? Stage::kStopped : Stage::kMissed;
        telemetry_.stop_time = obs.time;
        c = Brake(obs);
        c.gripper_write = true;
        c.gripper_position = 255;
        c.gripper_speed = 255;
        c.gripper_force = 255;
      }
      break;
    }
    case Stage::kStopped:
    case Stage::kMissed:
      telemetry_.phase = stage_ == Stage::kStopped ? ControllerPhase::kStopped : ControllerPhase::kMissed;
      c = Brake(obs);
      break;
  }
  return c;
}

std::unique_ptr<Controller> MakeCentrifugalWhip(const ControllerParams& params) {
  return std::make_unique<CentrifugalWhipController>(CentrifugalWhipFromParams(params));
}

}  // namespace slip

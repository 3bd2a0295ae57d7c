#include "controllers/common/grasp_procedure.h"

#include <algorithm>
#include <cmath>

namespace slip {
namespace {

constexpr std::uint8_t kObjectGrasped = static_cast<std::uint8_t>(GripperObjectStatus::kStoppedClosing);
constexpr double kSlopeTolerance = 0.5 * M_PI / 180.0;  // [rad] the wrist counts as at the slope
constexpr double kSlopeTimeout = 1.0;                   // [s] hand over at the latest after this

}  // namespace

GraspProcedureConfig GraspProcedureConfig::FromParams(const ControllerParams& p) {
  GraspProcedureConfig c;
  c.open_units = p.Integer("open_units", c.open_units, 0, 255);
  c.slope = p.Number("slope_deg", c.slope * 180.0 / M_PI, 0.0, 90.0) * M_PI / 180.0;
  c.release_wait = p.Number("release_wait_s", c.release_wait, 0.0, 60.0);
  c.settle = p.Number("settle_s", c.settle, 0.0, 60.0);
  c.validation_frames = p.Integer("validation_frames", c.validation_frames, 0, 1000);
  c.validation_timeout = p.Number("validation_timeout_s", c.validation_timeout, 0.01, 600.0);
  c.hand_over_after_slope = p.Flag("hand_over_after_slope", c.hand_over_after_slope);
  return c;
}

ControllerPhase TelemetryPhase(GraspPhase phase) noexcept {
  switch (phase) {
    case GraspPhase::kGrasp: return ControllerPhase::kGrasp;
    case GraspPhase::kRelease: return ControllerPhase::kRelease;
    case GraspPhase::kOpen: return ControllerPhase::kOpen;
    case GraspPhase::kValidate: return ControllerPhase::kValidate;
    case GraspPhase::kSlope: return ControllerPhase::kSlope;
    case GraspPhase::kSlip: return ControllerPhase::kSlip;
    case GraspPhase::kDone: return ControllerPhase::kStopped;
    case GraspPhase::kAborted: return ControllerPhase::kAborted;
  }
  return ControllerPhase::kNone;
}

bool BothPadsTouch(const Observation& obs, double counts) noexcept {
  for (int p = 0; p < kTactilePads; ++p) {
    double above = 0.0;
    for (int i = 0; i < kTaxelsPerPad; ++i) {
      const int k = p * kTaxelsPerPad + i;
      above += static_cast<double>(obs.tactile.s[k]) - obs.tactile_baseline.s[k];
    }
    if (!(above > counts)) return false;
  }
  return true;
}

void GraspProcedure::Reset(const GraspProcedureConfig& config, const Observation& first) {
  config_ = config;
  phase_ = GraspPhase::kGrasp;
  commanded_ = false;
  phase_start_ = first.time;
  valid_streak_ = 0;
  slope_time_ = -1.0;
  grasp_position_ = open_position_ = 0;
}

Command GraspProcedure::Step(const Observation& obs, bool frame_valid) noexcept {
  const double in_phase = obs.time - phase_start_;
  auto enter = [&](GraspPhase next) {
    phase_ = next;
    phase_start_ = obs.time;
    commanded_ = false;
  };
  switch (phase_) {
    case GraspPhase::kGrasp:
      // full grasp with full force while the person holds the object
      if (!commanded_) {
        commanded_ = true;
        return Command::Gripper(config_.grasp_position, config_.grasp_speed, config_.grasp_force);
      }
      if (obs.gripper.g_obj == kObjectGrasped) {
        enter(GraspPhase::kRelease);
      } else if (in_phase > config_.grasp_timeout) {
        enter(GraspPhase::kAborted);
      }
      return Command::Hold();
    case GraspPhase::kRelease:
      // the person lets go; then open n units from where the fingers stopped
      if (in_phase + 1e-9 < config_.release_wait) return Command::Hold();
      grasp_position_ = obs.gripper.g_po;
      open_position_ = static_cast<std::uint8_t>(std::clamp(grasp_position_ - config_.open_units, 0, 255));
      enter(GraspPhase::kOpen);
      commanded_ = true;
      return Command::Gripper(open_position_, config_.open_speed, config_.grasp_force);
    case GraspPhase::kOpen:
      if (in_phase + 1e-9 >= config_.settle) enter(GraspPhase::kValidate);
      return Command::Hold();
    case GraspPhase::kValidate: {
      // consecutive valid frames, then the initial slope hands over to the controller
      if (obs.tactile_fresh) valid_streak_ = frame_valid ? valid_streak_ + 1 : 0;
      if (valid_streak_ >= config_.validation_frames) {
        enter(config_.hand_over_after_slope ? GraspPhase::kSlope : GraspPhase::kSlip);
        slope_time_ = obs.time;
        Command c;
        c.arm_mode = ArmMode::kToolRotation;
        c.tool_rotation = config_.slope;
        return c;
      }
      if (in_phase > config_.validation_timeout) enter(GraspPhase::kAborted);
      return Command::Hold();
    }
    case GraspPhase::kSlope:
      // the wrist reached the slope (from the TCP pose): the controller takes over
      if (std::abs(obs.tool_rotation - config_.slope) <= kSlopeTolerance || in_phase >= kSlopeTimeout)
        enter(GraspPhase::kSlip);
      return Command::Hold();
    case GraspPhase::kSlip:
    case GraspPhase::kDone:
    case GraspPhase::kAborted:
      return Command::Hold();
  }
  return Command::Hold();
}

Command GraspProcedure::Close(const Observation& obs, std::uint8_t speed, std::uint8_t force) noexcept {
  phase_ = GraspPhase::kDone;
  phase_start_ = obs.time;
  return Command::Gripper(255, speed, force);
}

}  // namespace slip

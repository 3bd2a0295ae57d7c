#include "controllers/common/stopper.h"

#include "engine/core/config_error.h"

namespace slip {

StopperConfig StopperConfig::FromParams(const ControllerParams& p) {
  StopperConfig c;
  c.target = p.Number("target_deg", c.target * 180.0 / M_PI, -360.0, 360.0) * M_PI / 180.0;
  c.rate_hz = p.Number("rate_hz", c.rate_hz, 1.0, 10000.0);
  c.close_speed = static_cast<std::uint8_t>(p.Integer("close_speed", c.close_speed, 0, 255));
  c.close_force = static_cast<std::uint8_t>(p.Integer("close_force", c.close_force, 0, 255));
  c.touch_counts = p.Number("touch_counts", c.touch_counts, 0.0, 1e6);
  c.grasp = GraspProcedureConfig::FromParams(p);
  return c;
}

Stopper::Stopper(std::string name, const StopperConfig& config, bool reads_oracle)
    : config_(config), name_(std::move(name)), reads_oracle_(reads_oracle) {}

ControllerInfo Stopper::Info() const { return {name_, config_.rate_hz, reads_oracle_}; }

void Stopper::Reset(const RobotDescription& robot, const Observation& first) {
  procedure_.Reset(config_.grasp, first);
  telemetry_ = ControllerTelemetry{};
  telemetry_.target = config_.target;
  telemetry_.phase = procedure_.telemetry_phase();
  ResetEstimator(robot, first);
}

bool Stopper::FrameValid(const Observation& obs) const noexcept { return BothPadsTouch(obs, config_.touch_counts); }

Command Stopper::Step(const Observation& obs) noexcept {
  // estimate first, then the procedure until the slope, then the stop decision
  Update(obs);
  Command c;
  if (procedure_.slipping() && ShouldStop(obs)) {
    c = procedure_.Close(obs, config_.close_speed, config_.close_force);
    telemetry_.stop_time = obs.time;
  } else {
    c = procedure_.Step(obs, FrameValid(obs));
  }
  telemetry_.phase = procedure_.telemetry_phase();
  telemetry_.target = config_.target;
  return c;
}

bool Stopper::SetParameter(const std::string& key, const std::string& value) {
  if (key != "target_deg") return false;
  ControllerParams p({{key, value}}, "event");
  config_.target = p.Number(key, 0.0, -360.0, 360.0) * M_PI / 180.0;
  return true;
}

}  // namespace slip

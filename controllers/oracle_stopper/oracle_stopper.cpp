#include "controllers/oracle_stopper/oracle_stopper.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace slip {
namespace {

constexpr double kRateTimeConstant = 0.02;  // [s] low-pass of the finite-difference rate

}  // namespace

OracleStopper::OracleStopper(const StopperConfig& config, double lead)
    : Stopper("oracle_stopper", config, /*reads_oracle=*/true), lead_(lead) {}

void OracleStopper::ResetEstimator(const RobotDescription&, const Observation& first) {
  angle0_ = std::isfinite(first.oracle.in_hand_angle) ? first.oracle.in_hand_angle : 0.0;
  previous_ = previous_time_ = rate_ = 0.0;
  has_previous_ = false;
}

void OracleStopper::Update(const Observation& obs) noexcept {
  // true world tilt and its (low-passed) rate
  if (!std::isfinite(obs.oracle.in_hand_angle)) return;
  const double tilt = obs.oracle.in_hand_angle - angle0_ + obs.tool_rotation;
  const double dt = obs.time - previous_time_;
  if (has_previous_ && dt > 0.0) {
    const double alpha = dt / (dt + kRateTimeConstant);
    rate_ += alpha * ((tilt - previous_) / dt - rate_);
  }
  previous_ = tilt;
  previous_time_ = obs.time;
  has_previous_ = true;
  telemetry_.estimate = tilt;
}

bool OracleStopper::ShouldStop(const Observation&) const noexcept {
  return has_previous_ && previous_ + lead_ * std::max(0.0, rate_) >= config_.target;
}

bool OracleStopper::SetParameter(const std::string& key, const std::string& value) {
  if (key != "lead_s") return Stopper::SetParameter(key, value);
  lead_ = ControllerParams({{key, value}}, "event").Number(key, 0.0, 0.0, 10.0);
  return true;
}

std::unique_ptr<Controller> MakeOracleStopper(const ControllerParams& params) {
  const double lead = params.Number("lead_s", 0.04, 0.0, 10.0);
  return std::make_unique<OracleStopper>(StopperConfig::FromParams(params), lead);
}

}  // namespace slip

#include "controllers/timed_stopper/timed_stopper.h"

#include <memory>

namespace slip {

TimedStopper::TimedStopper(const StopperConfig& config, double close_after)
    : Stopper("timed_stopper", config), close_after_(close_after) {}

void TimedStopper::ResetEstimator(const RobotDescription&, const Observation&) {}

void TimedStopper::Update(const Observation&) noexcept {}

bool TimedStopper::ShouldStop(const Observation& obs) const noexcept {
  return obs.time - procedure().slope_time() + 1e-9 >= close_after_;
}

bool TimedStopper::SetParameter(const std::string& key, const std::string& value) {
  if (key != "close_after_s") return Stopper::SetParameter(key, value);
  close_after_ = ControllerParams({{key, value}}, "event").Number(key, 0.0, 0.0, 3600.0);
  return true;
}

std::unique_ptr<Controller> MakeTimedStopper(const ControllerParams& params) {
  const double close_after = params.Number("close_after_s", 3.0, 0.0, 3600.0);
  return std::make_unique<TimedStopper>(StopperConfig::FromParams(params), close_after);
}

}  // namespace slip

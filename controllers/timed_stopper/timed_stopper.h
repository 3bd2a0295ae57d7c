#pragma once
// timed_stopper: the open-loop baseline. Runs the grasp procedure and closes the gripper a fixed
// time after the initial slope was commanded, whatever the tactile frames say. The time must be
// calibrated per object (`slipsim evaluate` does it from a calibration slip that is not a trial).

#include <memory>

#include "controllers/common/stopper.h"

namespace slip {

class TimedStopper final : public Stopper {
 public:
  /// `close_after` [s]: from the slope command to the stop.
  TimedStopper(const StopperConfig& config, double close_after);
  bool SetParameter(const std::string& key, const std::string& value) override;
  double close_after() const { return close_after_; }

 protected:
  void ResetEstimator(const RobotDescription& robot, const Observation& first) override;
  void Update(const Observation& obs) noexcept override;
  bool ShouldStop(const Observation& obs) const noexcept override;

 private:
  double close_after_;
};

/// Reads `close_after_s` (default 3 s) and the stopper keys.
std::unique_ptr<Controller> MakeTimedStopper(const ControllerParams& params);

}  // namespace slip

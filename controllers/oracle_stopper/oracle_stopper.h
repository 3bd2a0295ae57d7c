#pragma once
// oracle_stopper: the upper-bound baseline. The only controller that reads ground truth, through
// the explicitly named Observation::oracle channel (ControllerInfo::reads_oracle; every output of
// a run with it says "oracle"). It knows the object's true world tilt (in-hand angle since the
// start + the tool rotation) and its rate, and closes when the tilt extrapolated over `lead`
// reaches the target: a perfect sensor with the same gripper latency and closing speed.

#include <memory>

#include "controllers/common/stopper.h"

namespace slip {

class OracleStopper final : public Stopper {
 public:
  /// `lead` [s]: how far ahead the true angle is extrapolated at its current rate.
  OracleStopper(const StopperConfig& config, double lead);
  bool SetParameter(const std::string& key, const std::string& value) override;

 protected:
  void ResetEstimator(const RobotDescription& robot, const Observation& first) override;
  void Update(const Observation& obs) noexcept override;
  bool ShouldStop(const Observation& obs) const noexcept override;

 private:
  double lead_;
  double angle0_ = 0.0;      // [rad] oracle angle at the start
  double previous_ = 0.0;    // [rad] previous tilt
  double previous_time_ = 0.0;
  double rate_ = 0.0;        // [rad/s] low-passed
  bool has_previous_ = false;
};

/// Reads `lead_s` (default 0.04 s) and the stopper keys.
std::unique_ptr<Controller> MakeOracleStopper(const ControllerParams& params);

}  // namespace slip

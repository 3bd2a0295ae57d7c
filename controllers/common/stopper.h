#pragma once
// The common shape of the paper's stopping controllers: the grasp procedure, then every tick an
// estimator update and a stop decision; the stop closes the gripper fully (finite speed, after
// the gripper's latency). Subclasses supply the estimator (DPM, oracle, clock).

#include <cstdint>
#include <string>

#include "controllers/common/grasp_procedure.h"
#include "engine/core/controller.h"

namespace slip {

struct StopperConfig {
  double target = 90.0 * M_PI / 180.0;  ///< [rad] goal angle (world tilt about the grasp axis)
  double rate_hz = 100.0;               ///< control rate
  std::uint8_t close_speed = 255;       ///< rSP of the stop (150 mm/s)
  std::uint8_t close_force = 255;       ///< rFR of the stop (235 N)
  double touch_counts = 40.0;           ///< [counts] per pad (sum of taxels) above baseline = touching
  GraspProcedureConfig grasp;

  /// Reads `target_deg`, `rate_hz`, `close_speed`, `close_force`, `touch_counts` and the grasp keys.
  static StopperConfig FromParams(const ControllerParams& params);
};

class Stopper : public Controller {
 public:
  Stopper(std::string name, const StopperConfig& config, bool reads_oracle = false);
  ControllerInfo Info() const override;
  void Reset(const RobotDescription& robot, const Observation& first) override;
  Command Step(const Observation& obs) noexcept final;
  /// `target_deg` at run time; subclasses add their own keys.
  bool SetParameter(const std::string& key, const std::string& value) override;

  const StopperConfig& config() const { return config_; }
  const GraspProcedure& procedure() const { return procedure_; }

 protected:
  virtual void ResetEstimator(const RobotDescription& robot, const Observation& first) = 0;
  /// Every tick before the decisions: consume the frame, update the estimate and telemetry.
  virtual void Update(const Observation& obs) noexcept = 0;
  /// The validation verdict on this tick's frame (default: both pads touch).
  virtual bool FrameValid(const Observation& obs) const noexcept;
  /// Called while slipping: close now?
  virtual bool ShouldStop(const Observation& obs) const noexcept = 0;

  StopperConfig config_;

 private:
  std::string name_;
  bool reads_oracle_;
  GraspProcedure procedure_;
};

}  // namespace slip

#pragma once
// free_slip: the paper's grasp procedure, then nothing: the wrist holds the slope and the object
// slips freely. The controller of every free-slip run (`slipsim slip`, the grid search, collect,
// slip scenes in `run`, `render` and `view`), on the simulated robot or a real one.

#include <memory>

#include "controllers/common/grasp_procedure.h"
#include "engine/core/controller.h"

namespace slip {

struct FreeSlipConfig {
  double rate_hz = 100.0;               ///< control rate [Hz]
  double touch_counts = 40.0;           ///< [counts] per pad (sum of taxels) above baseline = touching
  GraspProcedureConfig grasp;

  /// Reads `rate_hz`, `touch_counts` and the grasp keys (`open_units`, `slope_deg`, ...).
  static FreeSlipConfig FromParams(const ControllerParams& params);
};

class FreeSlipController final : public Controller {
 public:
  explicit FreeSlipController(const FreeSlipConfig& config) : config_(config) {}
  ControllerInfo Info() const override { return {"free_slip", config_.rate_hz, false}; }
  void Reset(const RobotDescription& robot, const Observation& first) override;
  /// The procedure's command; validation: both pads touch (touch_counts).
  Command Step(const Observation& obs) noexcept override;

  const FreeSlipConfig& config() const { return config_; }
  const GraspProcedure& procedure() const { return procedure_; }

 private:
  FreeSlipConfig config_;
  GraspProcedure procedure_;
};

std::unique_ptr<Controller> MakeFreeSlip(const ControllerParams& params);

}  // namespace slip

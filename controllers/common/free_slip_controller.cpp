#include "controllers/common/free_slip_controller.h"

namespace slip {

FreeSlipConfig FreeSlipConfig::FromParams(const ControllerParams& p) {
  FreeSlipConfig c;
  c.rate_hz = p.Number("rate_hz", c.rate_hz, 1.0, 10000.0);
  c.touch_counts = p.Number("touch_counts", c.touch_counts, 0.0, 1e6);
  c.grasp = GraspProcedureConfig::FromParams(p);
  return c;
}

void FreeSlipController::Reset(const RobotDescription&, const Observation& first) {
  procedure_.Reset(config_.grasp, first);
  telemetry_ = ControllerTelemetry{};
  telemetry_.phase = procedure_.telemetry_phase();
}

Command FreeSlipController::Step(const Observation& obs) noexcept {
  const Command c = procedure_.Step(obs, BothPadsTouch(obs, config_.touch_counts));
  telemetry_.phase = procedure_.telemetry_phase();
  return c;
}

std::unique_ptr<Controller> MakeFreeSlip(const ControllerParams& params) {
  return std::make_unique<FreeSlipController>(FreeSlipConfig::FromParams(params));
}

}  // namespace slip

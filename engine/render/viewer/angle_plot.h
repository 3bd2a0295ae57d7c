#pragma once
// The angle over time (ImGui draw list): the truth, the controller's estimate, its 20-step
// prediction ahead of now with the MC-dropout band, the target line and the offset.

#include <vector>

#include "engine/core/controller.h"
#include "engine/scenario/experiment.h"

namespace slip::viewer {

struct AnglePlotStyle {
  float width = 520.0f, height = 220.0f;  // [px]
  double window = 8.0;                    // [s] of history shown
  double min_deg = -20.0, max_deg = 200.0;
};

void AnglePlot(const std::vector<ExperimentSample>& record, const ControllerTelemetry& telemetry, double target,
               double tick, const AnglePlotStyle& style = {});

}  // namespace slip::viewer

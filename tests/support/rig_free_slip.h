#pragma once
// The paper's procedure on a bare SlipRig up to the free slip, as the rig's benchmark and tests step it:
// the object held in a full grasp (0.3 s), the person lets go (0.3 s), the gripper opens `opening_units`
// from where the fingers stopped (0.3 s); then the slope, 10 deg through `drive`. Phases last the same time
// whatever the rig's step.

#include <cmath>
#include <cstdint>
#include <functional>

#include "engine/sim/slip_rig.h"
#include "engine/sim/tool_rotation_drive.h"

namespace slip::testing {

inline void StartFreeSlip(SlipRig& rig, ToolRotationDrive& drive, int opening_units) {
  const int phase_steps = static_cast<int>(std::lround(0.3 / rig.config().world.dt));
  rig.HoldObject(true);
  rig.CommandGripper(255, 255, 255);
  for (int i = 0; i < phase_steps; ++i) rig.Step();
  rig.HoldObject(false);
  for (int i = 0; i < phase_steps; ++i) rig.Step();
  rig.CommandGripper(static_cast<uint8_t>(rig.gripper_status().g_po - opening_units), 0, 255);
  for (int i = 0; i < phase_steps; ++i) rig.Step();
  drive.Command(10.0 * M_PI / 180.0);
}

/// When the in-hand angle first reaches 90 and 150 deg [s after the call]; -1 where it does not within
/// `seconds`. `step` advances the rig one step (the rig itself, or a drive that steps it).
struct SlipTimes {
  double to_90 = -1.0;
  double to_150 = -1.0;
};

inline SlipTimes TimeToAngles(SlipRig& rig, const std::function<void()>& step, double seconds) {
  SlipTimes out;
  const double t0 = rig.time();
  const int steps = static_cast<int>(std::lround(seconds / rig.config().world.dt));
  for (int i = 0; i < steps && out.to_150 < 0.0; ++i) {
    step();
    const double angle = rig.truth().angle;
    if (out.to_90 < 0.0 && angle >= M_PI / 2) out.to_90 = rig.time() - t0;
    if (angle >= 150.0 * M_PI / 180.0) out.to_150 = rig.time() - t0;
  }
  return out;
}

}  // namespace slip::testing

#pragma once
// The paper's procedure on a bare SlipRig up to the free slip, as the rig's benchmark and tests step it:
// the object held in a full grasp (0.3 s), the person lets go (0.3 s), the gripper opens `opening_units`
// from where the fingers stopped (0.3 s); then the slope, 10 deg through `drive`.

#include <cmath>
#include <cstdint>

#include "engine/sim/slip_rig.h"
#include "engine/sim/tool_rotation_drive.h"

namespace slip::testing {

inline void StartFreeSlip(SlipRig& rig, ToolRotationDrive& drive, int opening_units) {
  rig.HoldObject(true);
  rig.CommandGripper(255, 255, 255);
  for (int i = 0; i < 300; ++i) rig.Step();
  rig.HoldObject(false);
  for (int i = 0; i < 300; ++i) rig.Step();
  rig.CommandGripper(static_cast<uint8_t>(rig.gripper_status().g_po - opening_units), 0, 255);
  for (int i = 0; i < 300; ++i) rig.Step();
  drive.Command(10.0 * M_PI / 180.0);
}

}  // namespace slip::testing

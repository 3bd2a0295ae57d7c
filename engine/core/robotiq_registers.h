#pragma once
// The Robotiq 2F-85's status registers as the real gripper reports them (Modbus input bytes),
// shared by the simulated gripper, controllers and the hardware bridge.

#include <cstdint>

namespace slip {

/// gOBJ values (object detection status).
enum class GripperObjectStatus : std::uint8_t {
  kMoving = 0,           ///< fingers moving toward the requested position (or no go-to active)
  kStoppedOpening = 1,   ///< fingers stopped by contact while opening
  kStoppedClosing = 2,   ///< fingers stopped by contact while closing: an object is grasped
  kAtRequested = 3,      ///< fingers at the requested position, no object detected
};

/// Status registers as the real gripper reports them (Modbus input bytes / URCap variables).
struct RobotiqGripperStatus {
  std::uint8_t g_act = 1;  ///< gACT (ACT): 1 = activated. The model is always activated.
  std::uint8_t g_gto = 0;  ///< gGTO (GTO): 1 = a go-to (position or force command) is in effect
  std::uint8_t g_sta = 3;  ///< gSTA (STA): 0 reset, 1 activating, 3 activation complete; always 3 here
  std::uint8_t g_obj = 0;  ///< gOBJ (OBJ): a GripperObjectStatus value, 0 while gGTO == 0
  std::uint8_t g_flt = 0;  ///< gFLT (FLT): 0 = no fault; faults are not modelled
  std::uint8_t g_pr = 0;   ///< gPR (PRE): echo of the position request in effect, 0..255
  std::uint8_t g_po = 0;   ///< gPO (POS): actual position from the measured opening, 0..255
};

}  // namespace slip

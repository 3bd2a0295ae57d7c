#pragma once
// What a controller is doing, as one value of its telemetry (HUDs, recorders, metrics); outputs
// print it by name.

#include <cstdint>

namespace slip {

enum class ControllerPhase : std::uint8_t {
  kNone,       ///< the controller publishes no phase
  kManual,     ///< a person drives it (keyboard)
  kGrasp,      ///< the grasp procedure: full grasp commanded, waiting for the object
  kRelease,    ///< holding the full grasp while the person lets go
  kOpen,       ///< opening n units, settling
  kValidate,   ///< counting consecutive valid frames
  kSlope,      ///< the initial slope commanded, the wrist turning to it
  kSlip,       ///< the object slips; the controller's own logic runs
  kStopped,    ///< the controller closed the gripper (its stop)
  kAborted,    ///< the grasp or its validation failed: holds
  kApproach,   ///< keep-orientation: waiting for the tilt to hold
  kCatch,      ///< keep-orientation: tightening to catch the object
  kHold,       ///< keep-orientation: regulating the slip while the wrist turns
  kLock,       ///< keep-orientation: closed after the turn
  kDone,       ///< the controller's task is over
  kWhip,       ///< centrifugal: the base swing
  kCoast,      ///< centrifugal: braking, the object still turning
  kMissed,     ///< centrifugal: the swing ended without reaching the target
};

/// The name outputs print ("grasp", "slip", ...; "" for kNone).
constexpr const char* ControllerPhaseName(ControllerPhase phase) noexcept {
  switch (phase) {
    case ControllerPhase::kNone: return "";
    case ControllerPhase::kManual: return "manual";
    case ControllerPhase::kGrasp: return "grasp";
    case ControllerPhase::kRelease: return "release";
    case ControllerPhase::kOpen: return "open";
    case ControllerPhase::kValidate: return "validate";
    case ControllerPhase::kSlope: return "slope";
    case ControllerPhase::kSlip: return "slip";
    case ControllerPhase::kStopped: return "stopped";
    case ControllerPhase::kAborted: return "aborted";
    case ControllerPhase::kApproach: return "approach";
    case ControllerPhase::kCatch: return "catch";
    case ControllerPhase::kHold: return "hold";
    case ControllerPhase::kLock: return "lock";
    case ControllerPhase::kDone: return "done";
    case ControllerPhase::kWhip: return "whip";
    case ControllerPhase::kCoast: return "coast";
    case ControllerPhase::kMissed: return "missed";
  }
  return "";
}

/// The initial slope has been commanded (the free slip, or the controller's logic, has begun).
constexpr bool SlopeCommanded(ControllerPhase phase) noexcept {
  return phase == ControllerPhase::kSlope || phase == ControllerPhase::kSlip;
}

}  // namespace slip

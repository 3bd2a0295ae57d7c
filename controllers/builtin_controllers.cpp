#include "controllers/builtin_controllers.h"

#include "controllers/centrifugal_whip/centrifugal_whip_controller.h"
#include "controllers/common/free_slip_controller.h"
#include "controllers/dpm_stopper/dpm_stopper.h"
#include "controllers/hold_orientation/hold_orientation_controller.h"
#include "controllers/keyboard/keyboard_controller.h"
#include "controllers/oracle_stopper/oracle_stopper.h"
#include "controllers/timed_stopper/timed_stopper.h"

namespace slip {

void RegisterBuiltinControllers(ControllerRegistry& r) {
  r.Register("dpm_stopper", "the paper's fc(v, l): close when the DPM's v[l] >= target (needs model=FILE)",
             MakeDpmStopper);
  r.Register("timed_stopper", "open-loop baseline: close a calibrated time after the slope (close_after_s)",
             MakeTimedStopper);
  r.Register("oracle_stopper", "ORACLE upper bound: reads the true angle, closes when it will reach the target",
             MakeOracleStopper);
  r.Register("free_slip", "the grasp procedure, then hold the slope: nothing stops the object (open_units)",
             MakeFreeSlip);
  r.Register("keyboard", "a person's controller for the viewer (queued open/close/turn/slope events)",
             MakeKeyboardController);
  r.Register("hold_orientation", "dynamic (a): the wrist turns, the grip regulates slip to keep the world orientation",
             MakeHoldOrientation);
  r.Register("centrifugal_whip", "dynamic (b): a fast base swing turns the object to the target, no wrist rotation",
             MakeCentrifugalWhip);
}

const ControllerRegistry& BuiltinControllers() {
  static const ControllerRegistry registry = [] {
    ControllerRegistry r;
    RegisterBuiltinControllers(r);
    return r;
  }();
  return registry;
}

}  // namespace slip

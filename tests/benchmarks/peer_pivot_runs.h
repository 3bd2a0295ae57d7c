#pragma once
// The pinch pivot run the same way on three models: the MuJoCo peer, slipsim's rig (SlipRig, force
// mode) and the pivot ODE (SimulatePivot). This file is the one place the peer benchmark uses the
// rig's and the ODE's API.

#include <string>

#include "engine/core/pivot_model.h"
#include "engine/sim/slip_rig.h"
#include "tests/benchmarks/mujoco_pinch_pivot.h"

namespace slip {

/// The task every model runs: hold the object (no gravity) while the pads press with the grip
/// force, release it, let it turn for slip_seconds.
struct PeerTask {
  std::string object = "train_b";  // bundled id or URDF path
  double tilt = 0.0;               // start angle from upright [rad]
  double hold_seconds = 0.4;       // [s]
  double slip_seconds = 8.0;       // after release [s]
};

/// One model's free pivot, times from the release.
struct PivotRun {
  double t90 = -1.0;               // to 90 deg [s]; -1 = not reached
  double t150 = -1.0;              // to 150 deg [s]; -1 = not reached
  double normal_force = 0.0;       // mean per pad at the release [N] (the ODE: the commanded one)
};

/// Speed of a stepping loop: simulated time against wall-clock and thread CPU time.
struct LoopSpeed {
  double simulated_seconds = 0.0;  // [s]
  double wall_seconds = 0.0;       // [s]
  double cpu_seconds = 0.0;        // this thread's CPU time [s] (less hurt by a loaded machine)
  double RealTimeFactor() const { return wall_seconds > 0.0 ? simulated_seconds / wall_seconds : 0.0; }
  double CpuRealTimeFactor() const { return cpu_seconds > 0.0 ? simulated_seconds / cpu_seconds : 0.0; }
};

/// The rig's configuration for the task: the object at its tilt, 1 kHz, tactile on (always).
SlipRigConfig PeerRigConfig(const PeerTask& task);

/// The peer's spec for the task, from the same object URDF and the rig's gripper URDF and world.
PinchPeerSpec PeerSpec(const PeerTask& task);

/// The rig's pivot quantities for the task (what the ODE takes).
PivotQuantities PeerPivotQuantities(const PeerTask& task);

/// The pivot ODE at a per-pad grip force: the rig's whole pad law when `pad_law` (breakaway, rate
/// strengthening, limit-surface coupling), else Coulomb torsion of both pads only.
PivotParameters PeerOdeParameters(const PivotQuantities& q, double force, bool pad_law);

PivotRun RunMujocoPivot(const PinchPeerSpec& spec, const PeerTask& task, double force);
PivotRun RunRigPivot(const PeerTask& task, double force);
PivotRun RunOdePivot(const PivotQuantities& q, const PeerTask& task, double force, bool pad_law);

/// Times the stepping loop of the first `window` seconds after the release (each model holding and
/// turning the object), repeated from the release state until `total` simulated seconds are timed.
LoopSpeed TimeMujocoPivot(const PinchPeerSpec& spec, const PeerTask& task, double force, double window, double total);
LoopSpeed TimeRigPivot(const PeerTask& task, double force, double window, double total);

/// The largest per-pad force [N] at which the ODE (with the rig's laws) still turns past 150 deg
/// within the task's slip time, so every model turns at it and below: a bisection to 1e-4 relative.
/// (Above it the static limit, shrunk by the weight's shear, holds the object at the tilt.)
double OdeSlipForce(const PivotQuantities& q, const PeerTask& task);

}  // namespace slip

#include "tests/benchmarks/peer_pivot_runs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "slip_build_info.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kOdeDt = 1e-4;  // [s] RK4 step of the ODE

int Steps(double seconds, double dt) { return static_cast<int>(std::lround(seconds / dt)); }

// records the first time each threshold is reached
struct Crossings {
  double t0 = 0.0;
  PivotRun* run = nullptr;
  void Update(double time, double angle) {
    if (run->t90 < 0.0 && angle >= 90.0 * kDeg) run->t90 = time - t0;
    if (run->t150 < 0.0 && angle >= 150.0 * kDeg) run->t150 = time - t0;
  }
};

// wall and thread CPU time of a stepping loop
class LoopTimer {
 public:
  LoopTimer() : wall_(std::chrono::steady_clock::now()), cpu_(ThreadCpu()) {}
  void AddTo(LoopSpeed& speed) const {
    speed.wall_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
    speed.cpu_seconds += ThreadCpu() - cpu_;
  }

 private:
  static double ThreadCpu() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

}  // namespace

SlipRigConfig PeerRigConfig(const PeerTask& task) {
  SlipRigConfig config;
  config.object_urdf = ResolveObjectUrdf(task.object);
  config.object_tilt = task.tilt;
  config.gripper_urdf = std::string(SLIP_SOURCE_DIR) + "/assets/robots/robotiq_2f85_tactile/robotiq_2f85_tactile.urdf";
  return config;
}

PinchPeerSpec PeerSpec(const PeerTask& task) {
  const SlipRigConfig rig = PeerRigConfig(task);
  return PinchPeerSpecFromUrdfs(rig.object_urdf, rig.gripper_urdf, task.tilt, rig.world.gravity, rig.world.dt);
}

PivotQuantities PeerPivotQuantities(const PeerTask& task) { return SlipRig(PeerRigConfig(task)).pivot(); }

PivotParameters PeerOdeParameters(const PivotQuantities& q, double force, bool pad_law) {
  PivotParameters p;
  p.mass = q.mass;
  p.com_distance = q.com_distance;
  p.inertia_about_axis = q.inertia_about_axis;
  p.contacts = 2;
  if (pad_law) {
    // the rig's whole pad law: breakaway, rate strengthening, limit-surface coupling
    PivotPadContact pad;
    pad.rubber = q.rubber;
    pad.static_friction = q.friction;
    pad.normal_force = force;
    pad.patch_mean_radius = q.patch_mean_radius;
    pad.limit_surface = q.limit_surface;
    p.pad = pad;
  } else {
    p.torsional_limit_per_contact = q.TorsionalLimit(force);
  }
  return p;
}

PivotRun RunMujocoPivot(const PinchPeerSpec& spec, const PeerTask& task, double force) {
  MujocoPinchPivot peer(spec);
  peer.HoldObject(true);
  peer.CommandForce(force);
  for (int i = 0; i < Steps(task.hold_seconds, spec.dt); ++i) peer.Step();
  PivotRun run;
  run.normal_force = 0.5 * (peer.PadForce(0).normal + peer.PadForce(1).normal);
  peer.HoldObject(false);
  Crossings crossings{peer.time(), &run};
  const int steps = Steps(task.slip_seconds, spec.dt);
  for (int i = 0; i < steps; ++i) {
    peer.Step();
    crossings.Update(peer.time(), peer.angle());
  }
  return run;
}

PivotRun RunRigPivot(const PeerTask& task, double force) {
  const SlipRigConfig config = PeerRigConfig(task);
  SlipRig rig(config);
  rig.HoldObject(true);
  rig.CommandGripperForce(force);
  for (int i = 0; i < Steps(task.hold_seconds, config.world.dt); ++i) rig.Step();
  PivotRun run;
  run.normal_force = 0.5 * (rig.truth().normal_force[0] + rig.truth().normal_force[1]);
  rig.HoldObject(false);
  Crossings crossings{rig.time(), &run};
  const int steps = Steps(task.slip_seconds, config.world.dt);
  for (int i = 0; i < steps; ++i) {
    rig.Step();
    crossings.Update(rig.time(), rig.truth().angle);
  }
  return run;
}

PivotRun RunOdePivot(const PivotQuantities& q, const PeerTask& task, double force, bool pad_law) {
  const PivotTrajectory tr = SimulatePivot(PeerOdeParameters(q, force, pad_law), task.tilt, 0.0, task.slip_seconds, kOdeDt);
  PivotRun run;
  run.normal_force = force;
  const double t90 = tr.TimeToReach(90.0 * kDeg), t150 = tr.TimeToReach(150.0 * kDeg);
  run.t90 = std::isnan(t90) ? -1.0 : t90;
  run.t150 = std::isnan(t150) ? -1.0 : t150;
  return run;
}

LoopSpeed TimeMujocoPivot(const PinchPeerSpec& spec, const PeerTask& task, double force, double window, double total) {
  MujocoPinchPivot peer(spec);
  peer.HoldObject(true);
  peer.CommandForce(force);
  for (int i = 0; i < Steps(task.hold_seconds, spec.dt); ++i) peer.Step();
  peer.HoldObject(false);
  peer.SaveState();
  const int steps = std::max(1, Steps(window, spec.dt));
  LoopSpeed speed;
  while (speed.simulated_seconds < total) {
    peer.RestoreState();
    const LoopTimer timer;
    for (int i = 0; i < steps; ++i) peer.Step();
    timer.AddTo(speed);
    speed.simulated_seconds += steps * spec.dt;
  }
  return speed;
}

LoopSpeed TimeRigPivot(const PeerTask& task, double force, double window, double total) {
  const SlipRigConfig config = PeerRigConfig(task);
  const int steps = std::max(1, Steps(window, config.world.dt));
  LoopSpeed speed;
  while (speed.simulated_seconds < total) {
    SlipRig rig(config);  // no state copy: a fresh rig from the same start
    rig.HoldObject(true);
    rig.CommandGripperForce(force);
    for (int i = 0; i < Steps(task.hold_seconds, config.world.dt); ++i) rig.Step();
    rig.HoldObject(false);
    const LoopTimer timer;
    for (int i = 0; i < steps; ++i) rig.Step();
    timer.AddTo(speed);
    speed.simulated_seconds += steps * config.world.dt;
  }
  return speed;
}

double OdeSlipForce(const PivotQuantities& q, const PeerTask& task) {
  // bracket: no torsion turns it; twice the force whose static torsion balances gravity at the tilt
  // holds it (the limit-surface share under the weight stays above one half there)
  PivotParameters p = PeerOdeParameters(q, 1.0, false);
  double lo = 0.0, hi = 2.0 * CriticalTorsionalLimit(p, task.tilt) / q.TorsionalLimit(1.0);
  while (hi - lo > 1e-4 * hi) {
    const double mid = 0.5 * (lo + hi);
    (RunOdePivot(q, task, mid, true).t150 >= 0.0 ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace slip

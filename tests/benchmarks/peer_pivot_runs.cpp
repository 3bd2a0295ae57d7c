#include "tests/benchmarks/peer_pivot_runs.h"

#include <chrono>
#include <cmath>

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

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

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

PivotParameters PeerOdeParameters(const PivotQuantities& q, double force, bool viscous) {
  PivotParameters p;
  p.mass = q.mass;
  p.com_distance = q.com_distance;
  p.inertia_about_axis = q.inertia_about_axis;
  p.torsional_limit_per_contact = q.TorsionalLimit(force);
  p.contacts = 2;
  if (viscous) {
    p.viscous = 2.0 * q.torsional_viscous * force;  // beta N per pad, both pads
    p.viscous_saturation_speed = q.viscous_saturation_speed;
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
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    peer.Step();
    crossings.Update(peer.time(), peer.angle());
  }
  run.wall_seconds = Seconds(std::chrono::steady_clock::now() - start);
  run.simulated_seconds = steps * spec.dt;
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
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    rig.Step();
    crossings.Update(rig.time(), rig.truth().angle);
  }
  run.wall_seconds = Seconds(std::chrono::steady_clock::now() - start);
  run.simulated_seconds = steps * config.world.dt;
  return run;
}

PivotRun RunOdePivot(const PivotQuantities& q, const PeerTask& task, double force, bool viscous) {
  const PivotTrajectory tr = SimulatePivot(PeerOdeParameters(q, force, viscous), task.tilt, 0.0, task.slip_seconds, kOdeDt);
  PivotRun run;
  run.normal_force = force;
  const double t90 = tr.TimeToReach(90.0 * kDeg), t150 = tr.TimeToReach(150.0 * kDeg);
  run.t90 = std::isnan(t90) ? -1.0 : t90;
  run.t150 = std::isnan(t150) ? -1.0 : t150;
  return run;
}

double OdeSlipForce(const PivotQuantities& q, const PeerTask& task) {
  // bracket: no torsion turns it; the force whose Coulomb torsion balances gravity at the tilt holds it
  PivotParameters p = PeerOdeParameters(q, 1.0, true);
  double lo = 0.0, hi = CriticalTorsionalLimit(p, task.tilt) / q.TorsionalLimit(1.0);
  while (hi - lo > 1e-4 * hi) {
    const double mid = 0.5 * (lo + hi);
    (RunOdePivot(q, task, mid, true).t150 >= 0.0 ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace slip

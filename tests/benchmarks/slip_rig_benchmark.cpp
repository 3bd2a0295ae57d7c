// The slip scene of issue 3: UR5 (kinematic, servo at 125 Hz) + 2F-85 with tactile pads + an
// object slipping freely, physics at 1 kHz. "real_time_factor" = simulated s per wall-clock s;
// "skipped_pairs_per_step": narrowphase calls skipped by the separation bound, per step;
// "pgs_sweeps_per_step": the solver's sweeps per step, all its calls together (the pinch takes nearly all;
// a call with nothing to converge stops after one).

#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "engine/scenario/calibration.h"
#include "engine/scenario/slip_procedure.h"
#include "engine/sim/tool_rotation_drive.h"
#include "tests/support/rig_free_slip.h"

namespace slip {
namespace {

void BM_SlipRigStep(benchmark::State& state) {
  SlipRigConfig config;
  // the object at its calibrated (grid-searched) opening: a free slip, not a drop
  const std::string id = state.range(0) == 0 ? "train_b" : "train_a";
  const int opening = *ActiveCalibration().OpeningUnits(id);
  config.object_urdf = ResolveObjectUrdf(id);
  config.world.solver_iterations = static_cast<int>(state.range(1));
  config.world.skip_separated_pairs = state.range(2) != 0;
  config.world.multibody_warm_start = static_cast<double>(state.range(3));
  config.world.exact_sphere_contacts = state.range(4) != 0;
  SlipRig rig(config);
  ToolRotationDrive drive(rig);
  testing::StartFreeSlip(rig, drive, opening);
  // the counters count the timed steps only
  const World& world = rig.world();
  const int64_t steps0 = world.step_count(), skipped0 = world.skipped_pair_checks(), sweeps0 = world.solver_sweeps();
  for (auto _ : state) benchmark::DoNotOptimize(drive.Step());
  const double steps = static_cast<double>(world.step_count() - steps0);
  state.counters["angle_deg"] = rig.truth().angle * 180.0 / M_PI;
  state.counters["skipped_pairs_per_step"] = static_cast<double>(world.skipped_pair_checks() - skipped0) / steps;
  state.counters["pgs_sweeps_per_step"] = static_cast<double>(world.solver_sweeps() - sweeps0) / steps;
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * config.world.dt, benchmark::Counter::kIsRate);
}
// args: object (0 train_b, 1 train_a), PGS iterations, skipping of separated pairs (1 on, 0 off), the
// solver's rows warm-started from the last step (1, the default) or started from zero (0, Bullet's
// default), the pads' contact points exact (1, the default) or from Bullet's GJK (0)
BENCHMARK(BM_SlipRigStep)
    ->ArgNames({"object", "iterations", "skip", "warm", "exact"})
    ->Args({0, 100, 1, 1, 1})
    ->Args({0, 100, 1, 1, 0})
    ->Args({0, 100, 1, 0, 1})
    ->Args({0, 100, 0, 1, 1})
    ->Args({0, 100, 0, 0, 0})
    ->Args({1, 100, 1, 1, 1})
    ->Args({1, 100, 1, 1, 0})
    ->Args({1, 100, 1, 0, 1})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace slip

BENCHMARK_MAIN();

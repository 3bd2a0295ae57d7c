// The default slip model is converged in its step and in its solver: Training B's free pivot at three grip
// forces gives the same times to 90 and 150 deg at half the step, with the solver run to a far tighter
// residual, and with its rows started from zero, as at the defaults (1 ms, 100 PGS iterations, residual
// 1e-12 N^2 s^2, rows warm-started from the last step).

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "engine/sim/slip_rig.h"
#include "tests/support/rig_free_slip.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Training B held at 30 deg with `force` per pad in force mode (0.4 s), then let go
testing::SlipTimes FreePivotTimes(const WorldConfig& world, double force) {
  SlipRigConfig config;
  config.object_urdf = ResolveObjectUrdf("train_b");
  config.object_tilt = 30.0 * kDeg;
  config.world = world;
  SlipRig rig(config);
  rig.HoldObject(true);
  rig.CommandGripperForce(force);
  const int hold_steps = static_cast<int>(std::lround(0.4 / world.dt));
  for (int i = 0; i < hold_steps; ++i) rig.Step();
  rig.HoldObject(false);
  return testing::TimeToAngles(rig, [&] { rig.Step(); }, 8.0);
}

void ExpectSameTimes(const testing::SlipTimes& reference, const testing::SlipTimes& other, double tolerance,
                     const std::string& what) {
  ASSERT_GT(reference.to_150, 0.0) << what;
  ASSERT_GT(other.to_150, 0.0) << what;
  EXPECT_NEAR(other.to_90 / reference.to_90, 1.0, tolerance)
      << what << ": t90 " << other.to_90 << " s against " << reference.to_90 << " s";
  EXPECT_NEAR(other.to_150 / reference.to_150, 1.0, tolerance)
      << what << ": t150 " << other.to_150 << " s against " << reference.to_150 << " s";
}

TEST(SlipRigConvergenceTest, ForceModeFreePivotIsTheSameAtHalfTheStepATighterResidualAndAColdStart) {
  const WorldConfig defaults;
  WorldConfig half_step = defaults;
  half_step.dt = 0.5e-3;
  WorldConfig converged_solver = defaults;
  converged_solver.solver_iterations = 1000;
  converged_solver.residual_threshold = 1e-16;
  WorldConfig cold_start = defaults;  // every solver row from zero, Bullet's multibody default
  cold_start.multibody_warm_start = 0.0;
  // measured: within 0.1 % on both (t90 0.473 / 0.523 / 0.575 s, t150 0.863 / 0.970 / 1.081 s)
  for (double force : {1.8, 2.0, 2.2}) {
    const testing::SlipTimes reference = FreePivotTimes(defaults, force);
    const testing::SlipTimes half = FreePivotTimes(half_step, force);
    const testing::SlipTimes tight = FreePivotTimes(converged_solver, force);
    const testing::SlipTimes cold = FreePivotTimes(cold_start, force);
    ExpectSameTimes(reference, half, 0.01, fmt::format("{} N, 0.5 ms step", force));
    ExpectSameTimes(reference, tight, 0.005, fmt::format("{} N, 1000 iterations to 1e-16", force));
    ExpectSameTimes(reference, cold, 0.005, fmt::format("{} N, cold start", force));
    RecordProperty(fmt::format("at_{:.1f}_N", force),
                   fmt::format("t90 {:.4f} / {:.4f} / {:.4f} / {:.4f} s, t150 {:.4f} / {:.4f} / {:.4f} / {:.4f} s "
                               "(1 ms, 0.5 ms, tight solver, cold start)",
                               reference.to_90, half.to_90, tight.to_90, cold.to_90, reference.to_150, half.to_150,
                               tight.to_150, cold.to_150));
  }
}

}  // namespace
}  // namespace slip

// The default slip model is converged in its step and in its solver: Training B's free pivot at three grip
// forces gives the same times to 90 and 150 deg at half the step, with the solver run to a far tighter
// residual, and with its rows started from zero, as at the defaults (1 ms, 100 PGS iterations, residual
// 1e-12 N^2 s^2, rows warm-started from the last step).

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "engine/sim/slip_rig.h"
#include "tests/support/rig_free_slip.h"
#include "tests/support/solver_variants.h"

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

TEST(SlipRigConvergenceTest, ForceModeFreePivotIsTheSameAtHalfTheStepATighterResidualAndAColdStart) {
  // measured: all within 0.1 % (t90 0.473 / 0.523 / 0.575 s, t150 0.863 / 0.970 / 1.081 s)
  for (double force : {1.8, 2.0, 2.2}) {
    const testing::SlipTimes reference = FreePivotTimes(WorldConfig{}, force);
    for (const testing::SolverVariant& v : testing::ConvergenceVariants()) {
      const testing::SlipTimes other = FreePivotTimes(v.world, force);
      testing::ExpectSameSlipTimes(reference, other, v.approximate ? 0.01 : 0.005,
                                   fmt::format("{} N, {}", force, v.name));
      RecordProperty(fmt::format("{:.1f} N, {}", force, v.name),
                     fmt::format("t90 {:.4f} s (default {:.4f}), t150 {:.4f} s (default {:.4f})", other.to_90,
                                 reference.to_90, other.to_150, reference.to_150));
    }
  }
}

}  // namespace
}  // namespace slip

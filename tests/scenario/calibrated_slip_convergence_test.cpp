// The register-mode free slips the experiments run (the paper's procedure at each training object's
// shipped grid-searched opening) are converged in the step and the solver: the same times to 90 and
// 150 deg at half the step and with the solver run to a far tighter residual; and a looser residual
// stays within 2 %; and starting the solver's rows from zero instead of the last step's impulses gives the
// same times.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>
#include <tuple>

#include "engine/scenario/calibration.h"
#include "engine/sim/slip_rig.h"
#include "engine/sim/tool_rotation_drive.h"
#include "tests/support/rig_free_slip.h"

namespace slip {
namespace {

testing::SlipTimes CalibratedSlipTimes(const std::string& object, const WorldConfig& world) {
  SlipRigConfig config;
  config.object_urdf = ResolveObjectUrdf(object);
  config.world = world;
  SlipRig rig(config);
  ToolRotationDrive drive(rig);
  testing::StartFreeSlip(rig, drive, *ActiveCalibration().OpeningUnits(object));
  return testing::TimeToAngles(rig, [&] { drive.Step(); }, 10.0);
}

TEST(CalibratedSlipConvergenceTest, TrainingObjectsSlipTheSameAtHalfTheStepATighterOrLooserResidualAndAColdStart) {
  const WorldConfig defaults;
  WorldConfig half_step = defaults;
  half_step.dt = 0.5e-3;
  WorldConfig converged_solver = defaults;
  converged_solver.solver_iterations = 1000;
  converged_solver.residual_threshold = 1e-16;
  // the speed setting: a residual of 1e-8 stops the solver after about half the sweeps
  WorldConfig loose_solver = defaults;
  loose_solver.residual_threshold = 1e-8;
  WorldConfig cold_start = defaults;  // every solver row from zero, Bullet's multibody default
  cold_start.multibody_warm_start = 0.0;
  // measured at the shipped openings (train_a 3, train_b 5): the half step within 0.7 %, the tight solver
  // within 0.1 %, the loose one within 0.5 %
  for (const std::string object : {"train_a", "train_b"}) {
    const testing::SlipTimes reference = CalibratedSlipTimes(object, defaults);
    ASSERT_GT(reference.to_150, 0.0) << object;
    for (const auto& [what, world, tolerance] :
         {std::tuple{"0.5 ms step", half_step, 0.02}, std::tuple{"1000 iterations to 1e-16", converged_solver, 0.005},
          std::tuple{"residual 1e-8", loose_solver, 0.02}, std::tuple{"cold start", cold_start, 0.005}}) {
      const testing::SlipTimes other = CalibratedSlipTimes(object, world);
      ASSERT_GT(other.to_150, 0.0) << object << ", " << what;
      EXPECT_NEAR(other.to_90 / reference.to_90, 1.0, tolerance)
          << object << ", " << what << ": t90 " << other.to_90 << " s against " << reference.to_90 << " s";
      EXPECT_NEAR(other.to_150 / reference.to_150, 1.0, tolerance)
          << object << ", " << what << ": t150 " << other.to_150 << " s against " << reference.to_150 << " s";
      RecordProperty(fmt::format("{}, {}", object, what),
                     fmt::format("t90 {:.4f} s (default {:.4f}), t150 {:.4f} s (default {:.4f})", other.to_90,
                                 reference.to_90, other.to_150, reference.to_150));
    }
  }
}

}  // namespace
}  // namespace slip

// The register-mode free slips the experiments run (the paper's procedure at each training object's
// shipped grid-searched opening) are converged in the step and the solver: the same times to 90 and
// 150 deg at half the step, with the solver run to a far tighter residual, and with its rows started
// from zero; and a looser residual (scenes' `solver_residual`) stays within 2 %.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>

#include "engine/scenario/calibration.h"
#include "engine/sim/slip_rig.h"
#include "engine/sim/tool_rotation_drive.h"
#include "tests/support/rig_free_slip.h"
#include "tests/support/solver_variants.h"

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
  std::vector<testing::SolverVariant> variants = testing::ConvergenceVariants();
  WorldConfig loose;
  loose.residual_threshold = 1e-8;
  variants.push_back({"residual 1e-8", loose, true});
  // measured at the shipped openings (train_a 3, train_b 5): the half step within 0.7 %, the tight solver
  // and the cold start to the millisecond, the loose residual within 0.2 %
  for (const std::string object : {"train_a", "train_b"}) {
    const testing::SlipTimes reference = CalibratedSlipTimes(object, WorldConfig{});
    for (const testing::SolverVariant& v : variants) {
      const testing::SlipTimes other = CalibratedSlipTimes(object, v.world);
      testing::ExpectSameSlipTimes(reference, other, v.approximate ? 0.02 : 0.005, object + ", " + v.name);
      RecordProperty(fmt::format("{}, {}", object, v.name),
                     fmt::format("t90 {:.4f} s (default {:.4f}), t150 {:.4f} s (default {:.4f})", other.to_90,
                                 reference.to_90, other.to_150, reference.to_150));
    }
  }
}

}  // namespace
}  // namespace slip

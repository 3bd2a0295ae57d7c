#pragma once
// What a convergence test holds the default slip model against: half the step, the solver run far
// tighter, the solver's rows started from zero (Bullet's multibody default) instead of from the last
// step's impulses, and the pads' contact points from Bullet's GJK instead of the exact sphere-hull
// query; and the check that two free slips reach 90 and 150 deg at the same times.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/sim/world_config.h"
#include "tests/support/rig_free_slip.h"

namespace slip::testing {

struct SolverVariant {
  std::string name;
  WorldConfig world;
  bool approximate = false;  // changes the answer within the method's accuracy (another step, a looser residual)
};

inline std::vector<SolverVariant> ConvergenceVariants() {
  const WorldConfig defaults;
  WorldConfig half_step = defaults;
  half_step.dt = 0.5e-3;
  WorldConfig tight = defaults;
  tight.solver_iterations = 1000;
  tight.residual_threshold = 1e-16;
  WorldConfig cold = defaults;
  cold.multibody_warm_start = 0.0;
  WorldConfig gjk = defaults;
  gjk.exact_sphere_contacts = false;
  return {{"0.5 ms step", half_step, true},
          {"1000 iterations to 1e-16", tight},
          {"cold start", cold},
          {"GJK pad contacts", gjk}};
}

/// t90 and t150 of `other` within `tolerance` (relative) of the reference's; both must reach 150 deg.
inline void ExpectSameSlipTimes(const SlipTimes& reference, const SlipTimes& other, double tolerance,
                                const std::string& what) {
  ASSERT_GT(reference.to_150, 0.0) << what << ": the reference does not reach 150 deg";
  ASSERT_GT(other.to_150, 0.0) << what << ": does not reach 150 deg";
  EXPECT_NEAR(other.to_90 / reference.to_90, 1.0, tolerance)
      << what << ": t90 " << other.to_90 << " s against " << reference.to_90 << " s";
  EXPECT_NEAR(other.to_150 / reference.to_150, 1.0, tolerance)
      << what << ": t150 " << other.to_150 << " s against " << reference.to_150 << " s";
}

}  // namespace slip::testing

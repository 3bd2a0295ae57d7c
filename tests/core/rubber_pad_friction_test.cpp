// The pads' friction law: breakaway, the linear then logarithmic rise with slip speed, no cap, and the
// limit-surface share.

#include "engine/core/rubber_pad_friction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace slip {
namespace {

TEST(RubberPadFrictionTest, BreaksAwayToTheKineticRatioAndRisesWithoutACap) {
  const RubberPadFriction law;  // the shipped default
  EXPECT_DOUBLE_EQ(SlidingFrictionRatio(law, 0.0), law.kinetic_ratio);
  // below v0 the rise is linear with slope c / v0 (within the log's curvature)
  const double v = 1e-3 * law.reference_speed;
  EXPECT_NEAR((SlidingFrictionRatio(law, v) - law.kinetic_ratio) / v, law.rate_strengthening / law.reference_speed,
              1e-3 * law.rate_strengthening / law.reference_speed);
  // far above v0 each e-fold of speed adds c
  const double high = 1e3 * law.reference_speed;
  EXPECT_NEAR(SlidingFrictionRatio(law, std::exp(1.0) * high) - SlidingFrictionRatio(law, high), law.rate_strengthening,
              1e-3 * law.rate_strengthening);
  // monotone in |v| over ten decades, symmetric in sign
  double previous = SlidingFrictionRatio(law, 0.0);
  for (double s = 1e-7; s < 1e3; s *= 3.0) {
    const double now = SlidingFrictionRatio(law, s);
    EXPECT_GT(now, previous) << "at " << s << " m/s";
    EXPECT_DOUBLE_EQ(now, SlidingFrictionRatio(law, -s));
    previous = now;
  }
}

TEST(RubberPadFrictionTest, StaticLimitWithoutShearAndTheEllipseWithIt) {
  const RubberPadFriction law;
  const double mu = 0.7, r = 0.0052;
  PadPatchLoad load;
  load.normal_force = 2.0;
  load.sticking = true;
  EXPECT_DOUBLE_EQ(PadTorsionPerNewton(law, mu, r, load, true), mu * r);
  // the pad carrying 60 % of its Coulomb shear keeps sqrt(1 - 0.36) = 80 % of its torsion
  load.tangential_load = 0.6 * mu * load.normal_force;
  EXPECT_NEAR(PadTorsionPerNewton(law, mu, r, load, true), 0.8 * mu * r, 1e-15);
  EXPECT_DOUBLE_EQ(PadTorsionPerNewton(law, mu, r, load, false), mu * r);  // uncoupled
  // a pad whose shear uses its whole Coulomb capacity has no torsion left
  load.tangential_load = 2.0 * mu * load.normal_force;
  EXPECT_DOUBLE_EQ(PadTorsionPerNewton(law, mu, r, load, true), 0.0);
  // sliding: the coefficient of the slip speed at r_mean, for torsion and for the shear capacity alike
  load.sticking = false;
  load.spin_rate = 1.0;  // [rad/s] -> 5.2 mm/s
  load.tangential_load = 0.3;
  const double mu_v = mu * SlidingFrictionRatio(law, 1.0 * r);
  const double used = 0.3 / (mu_v * load.normal_force);
  EXPECT_NEAR(PadTorsionPerNewton(law, mu, r, load, true), mu_v * r * std::sqrt(1.0 - used * used), 1e-15);
}

TEST(RubberPadFrictionTest, RejectsNonPhysicalParameters) {
  RubberPadFriction law;
  EXPECT_NO_THROW(CheckRubberPadFriction(law));
  law.kinetic_ratio = 0.0;
  EXPECT_THROW(CheckRubberPadFriction(law), std::invalid_argument);
  law = RubberPadFriction{};
  law.kinetic_ratio = 1.2;
  EXPECT_THROW(CheckRubberPadFriction(law), std::invalid_argument);
  law = RubberPadFriction{};
  law.rate_strengthening = -1.0;
  EXPECT_THROW(CheckRubberPadFriction(law), std::invalid_argument);
  law = RubberPadFriction{};
  law.reference_speed = 0.0;
  EXPECT_THROW(CheckRubberPadFriction(law), std::invalid_argument);
  law.reference_speed = std::nan("");
  EXPECT_THROW(CheckRubberPadFriction(law), std::invalid_argument);
}

}  // namespace
}  // namespace slip

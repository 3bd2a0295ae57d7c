// The pad law: inverse, monotonic, the 1.3x-per-unit resolution and the 0..15-unit range.

#include "engine/sim/pad_compliance.h"

#include <gtest/gtest.h>

namespace slip {
namespace {

constexpr double kUnit = 0.000187;  // one position unit per finger [m]

TEST(PadComplianceTest, CompressionAndForceAreInverse) {
  const PadComplianceConfig pad;
  const SurfaceComplianceConfig rigid, skin{0.0004, 10.0};
  for (double f : {0.01, 0.5, 3.0, 7.999, 8.0, 8.001, 20.0, 235.0, 399.0}) {
    EXPECT_NEAR(PadForce(pad, PadCompression(pad, f)), f, 1e-9 * f);
    EXPECT_NEAR(SeriesForce(pad, rigid, SeriesCompression(pad, rigid, f)), f, 1e-9 * f);
    EXPECT_NEAR(SeriesForce(pad, skin, SeriesCompression(pad, skin, f)), f, 1e-8);
    EXPECT_GT(SeriesCompression(pad, skin, f), SeriesCompression(pad, rigid, f));
  }
  EXPECT_EQ(PadForce(pad, -1e-3), 0.0);
  EXPECT_EQ(SeriesForce(pad, skin, 0.0), 0.0);
}

TEST(PadComplianceTest, OpeningUnitsLowerTheForceGraduallyFromFullToZeroWithinFifteen) {
  const PadComplianceConfig pad;
  const SurfaceComplianceConfig rigid;
  const double full = SeriesCompression(pad, rigid, 235.0);
  double last = 235.0;
  for (int n = 1; n <= 15; ++n) {
    const double f = SeriesForce(pad, rigid, full - n * kUnit);
    EXPECT_LT(f, last) << n;
    // below the knee each unit divides the force by 1.3 (a little more near F0 = 0.3 N)
    if (last < pad.knee_force && f > 0.5) {
      EXPECT_GE(last / f, 1.29) << n;
      EXPECT_LE(last / f, 1.5) << n;
    }
    last = f;
  }
  EXPECT_LT(last, 1.0);  // by n = 15 well below a newton
}

}  // namespace
}  // namespace slip

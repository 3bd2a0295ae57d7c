// Seeded normal numbers: moments, and the same sequence for the same seed only.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/tactile/gaussian_source.h"

namespace slip {
namespace {

TEST(GaussianSourceTest, StandardNormalMoments) {
  GaussianSource g(11);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = g.Normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NEAR(sum4 / n, 3.0, 0.06);  // gaussian kurtosis
}

TEST(GaussianSourceTest, UniformStaysInsideTheOpenInterval) {
  GaussianSource g(3);
  for (int i = 0; i < 100000; ++i) {
    const double u = g.Uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(GaussianSourceTest, SeedFixesTheSequence) {
  GaussianSource a(5), b(5), c(6);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double za = a.Normal();
    EXPECT_EQ(za, b.Normal());
    differs = differs || za != c.Normal();
  }
  EXPECT_TRUE(differs);
  a.Seed(5);
  b.Seed(5);
  b.Normal();  // reseeding drops a cached spare value
  b.Seed(5);
  EXPECT_EQ(a.Normal(), b.Normal());
}

}  // namespace
}  // namespace slip

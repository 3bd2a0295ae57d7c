// The dynamic controllers' in-hand estimator: the oracle path, the DPM's convention offset and decision
// step, and the force normalization (a tighter grip scales the pattern, not the reading).

#include "controllers/dynamic_common/in_hand_estimator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/controllers/test_dpm_models.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

Observation Frame(double t, double scale) {
  Observation o;
  o.time = t;
  o.tactile_fresh = true;
  for (int k = 0; k < kFrameTaxels; ++k) {
    o.tactile_baseline.s[k] = 1000;
    o.tactile.s[k] = static_cast<uint16_t>(1000 + scale * ((k * 37) % 50 + 10));  // a fixed pattern
  }
  return o;
}

TEST(InHandEstimatorTest, OracleReadsTheTruthAndExtrapolatesItsRate) {
  InHandEstimatorConfig c;
  c.oracle = true;
  c.median_frames = 1;
  InHandEstimator e(c);
  Observation o;
  e.Reset(o);
  EXPECT_FALSE(e.Ready());  // the oracle channel is NaN for non-oracle runs
  o.oracle.in_hand_angle = 0.5;
  o.time = 0.01;
  e.Update(o);
  o.oracle.in_hand_angle = 0.51;
  o.time = 0.02;
  e.Update(o);
  ASSERT_TRUE(e.Ready());
  EXPECT_NEAR(e.Current(), 0.51 + 0.01, 1e-12);                   // one frame ahead at 1 rad/s
  EXPECT_NEAR(e.Ahead(), 0.51 + 0.01 * (c.lookahead + 1), 1e-12);
}

TEST(InHandEstimatorTest, DpmOutputLessTheConventionSlopeAtTheDecisionStep) {
  RegisterDpmModel("memory:ramp_dpm", testing::MakeRampDpmModel());  // v[k] = 0.5 + 0.05 k rad
  InHandEstimatorConfig c;
  c.model = "memory:ramp_dpm";
  c.lookahead = 5;
  InHandEstimator e(c);
  e.Reset(Frame(0.0, 1.0));
  for (int i = 1; i < kDpmWindow; ++i) e.Update(Frame(0.01 * i, 1.0));  // Reset pushed the first
  ASSERT_TRUE(e.Ready());
  EXPECT_NEAR(e.Current(), 0.5 - 10.0 * kDeg, 1e-6);
  EXPECT_NEAR(e.Ahead(), 0.75 - 10.0 * kDeg, 1e-6);
}

TEST(InHandEstimatorTest, ATighterGripReadsLikeTheLockedOne) {
  testing::RegisterRandomDpmModel();
  InHandEstimatorConfig c;
  c.model = "memory:random_dpm";
  c.median_frames = 1;
  auto run = [&](double later_scale, bool normalize) {
    c.force_normalize = normalize;
    InHandEstimator e(c);
    e.Reset(Frame(0.0, 1.0));
    for (int i = 1; i < 6; ++i) e.Update(Frame(0.01 * i, 1.0));
    e.LockForceReference();  // the grip of the validated opening
    for (int i = 6; i < 12; ++i) e.Update(Frame(0.01 * i, later_scale));
    return e.prediction();
  };
  const auto same = run(1.0, true), doubled = run(2.0, true), raw = run(2.0, false);
  for (int k = 0; k < kPredictionHorizon; ++k) EXPECT_EQ(same[k], doubled[k]) << k;
  double diff = 0.0;
  for (int k = 0; k < kPredictionHorizon; ++k) diff += std::abs(raw[k] - same[k]);
  EXPECT_GT(diff, 1e-4);  // without the normalization the grip changes the reading
}

}  // namespace
}  // namespace slip

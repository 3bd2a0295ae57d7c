// The paper's procedure on the rig: openings, monotonic slip speed, determinism, grid search.

#include "engine/scenario/slip_procedure.h"

#include <gtest/gtest.h>

namespace slip {
namespace {

SlipRigConfig TrainB(uint64_t seed = 1) {
  SlipRigConfig c;
  c.object_urdf = ResolveObjectUrdf("train_b");
  c.seed = seed;
  return c;
}

TEST(SlipProcedureTest, OpeningUnitsLowerTheForceGraduallyAndLargerOpeningsSlipFaster) {
  double last_force = 1e9;
  for (int n = 0; n <= 9; n += 3) {
    SlipProcedureConfig p;
    p.opening_units = n;
    p.seconds = 0.2;
    const SlipResult r = RunSlip(TrainB(), p);
    ASSERT_FALSE(r.failed) << r.failure;
    EXPECT_TRUE(r.validated);
    EXPECT_EQ(r.commanded_position, r.grasp_position - n);
    EXPECT_LT(r.force_at_slope[0], last_force) << "n " << n;
    last_force = r.force_at_slope[0];
  }
  EXPECT_GT(last_force, 0.0);
  // in force mode, a looser grip turns the object faster (monotonic)
  double last_time = 0.0;
  for (double force : {3.5, 3.0, 2.5}) {
    SlipProcedureConfig p;
    p.grip_force = force;
    p.seconds = 8.0;
    p.stop_past_180 = true;
    const SlipResult r = RunSlip(TrainB(), p);
    ASSERT_GT(r.time_to_90, 0.0) << force << " N";
    if (last_time > 0.0) {
      EXPECT_LT(r.time_to_90, last_time) << force << " N";
    }
    last_time = r.time_to_90;
  }
}

TEST(SlipProcedureTest, AStickingObjectEndsTheRunEarlyASlippingOneDoesNot) {
  // a full grasp (0 units open) sticks after the slope: stopped after the first stall window
  SlipProcedureConfig stuck;
  stuck.opening_units = 0;
  stuck.seconds = 6.0;
  stuck.stall_seconds = 1.0;
  const SlipResult s = RunSlip(TrainB(), stuck);
  ASSERT_FALSE(s.failed) << s.failure;
  EXPECT_TRUE(s.stalled);
  ASSERT_FALSE(s.samples.empty());
  EXPECT_LT(s.samples.back().time, 2.5);
  // at its grid-searched opening Training B slips through 180 deg without a stall
  SlipProcedureConfig slips = stuck;
  slips.opening_units = 9;
  slips.stop_past_180 = true;
  const SlipResult r = RunSlip(TrainB(), slips);
  EXPECT_FALSE(r.stalled);
  EXPECT_GT(r.time_to_180, 0.0);
}

TEST(SlipProcedureTest, SameSeedSameSlipOtherSeedOtherNoise) {
  SlipProcedureConfig p;
  p.opening_units = 9;
  p.seconds = 1.0;
  const SlipResult a = RunSlip(TrainB(5), p);
  const SlipResult b = RunSlip(TrainB(5), p);
  const SlipResult c = RunSlip(TrainB(6), p);
  ASSERT_EQ(a.samples.size(), 100u);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].angle, b.samples[i].angle);
    ASSERT_EQ(a.samples[i].frame.s, b.samples[i].frame.s);
    ASSERT_EQ(a.samples[i].frame.d, b.samples[i].frame.d);
  }
  bool differs = false;
  for (size_t i = 0; i < std::min(a.samples.size(), c.samples.size()); ++i)
    differs = differs || a.samples[i].frame.s != c.samples[i].frame.s;
  EXPECT_TRUE(differs);
}

TEST(SlipProcedureTest, AnOpeningThatLosesThePadsIsNotValidatedAndNeverSloped) {
  // 12 units open lets Training B's pads lose touch: the procedure aborts, as it would on a robot
  SlipProcedureConfig p;
  p.opening_units = 12;
  p.seconds = 1.0;
  const SlipResult r = RunSlip(TrainB(), p);
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_FALSE(r.validated);
  EXPECT_TRUE(r.samples.empty());
  EXPECT_EQ(r.commanded_position, r.grasp_position - 12);
}

TEST(SlipProcedureTest, GridSearchFindsTheTrainingObjectsOpening) {
  const GridSearchResult g = GridSearchOpening(TrainB(), 15, 7.0);
  ASSERT_GE(g.opening_units, 0);
  EXPECT_LE(g.opening_units, 15);
  EXPECT_GT(g.time_to_90, 0.0);
  EXPECT_LE(g.time_to_90, 7.0);
  // every smaller opening held the object below 90 deg
  for (int n = 0; n < g.opening_units; ++n) EXPECT_LE(g.max_angle_per_unit[n], M_PI / 2) << "n " << n;
}

}  // namespace
}  // namespace slip

// The slip trajectory hash: equal samples give equal values, one bit anywhere changes it.

#include "engine/scenario/slip_trajectory_hash.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slip {
namespace {

SlipResult ThreeSamples() {
  SlipResult r;
  for (int i = 0; i < 3; ++i) {
    SlipSample s;
    s.time = 0.01 * i;
    s.angle = 0.1 * i;
    s.label_angle = 0.1 * i + 0.002;
    s.normal_force = {0.8, 0.75};
    s.slip_distance = 1e-4 * i;
    s.frame.time = s.time;
    s.frame.s.fill(1000);
    s.frame.d = {12, -7};
    r.samples.push_back(s);
  }
  return r;
}

TEST(SlipTrajectoryHashTest, EqualSamplesHashEqual) {
  EXPECT_EQ(SlipTrajectoryHash(ThreeSamples()), SlipTrajectoryHash(ThreeSamples()));
  EXPECT_EQ(SlipTrajectoryHash(SlipResult{}), 1469598103934665603ull);  // FNV-1a of nothing
  SlipResult outside = ThreeSamples();
  outside.time_to_90 = 1.0;  // summaries are derived from the samples and not hashed again
  EXPECT_EQ(SlipTrajectoryHash(outside), SlipTrajectoryHash(ThreeSamples()));
}

TEST(SlipTrajectoryHashTest, OneBitAnywhereChangesIt) {
  const std::uint64_t h = SlipTrajectoryHash(ThreeSamples());
  SlipResult angle = ThreeSamples();
  angle.samples[2].angle = std::nextafter(angle.samples[2].angle, 1.0);
  EXPECT_NE(SlipTrajectoryHash(angle), h);
  SlipResult taxel = ThreeSamples();
  taxel.samples[1].frame.s[55] = 1001;
  EXPECT_NE(SlipTrajectoryHash(taxel), h);
  SlipResult dynamic = ThreeSamples();
  dynamic.samples[0].frame.d[1] = -6;
  EXPECT_NE(SlipTrajectoryHash(dynamic), h);
  SlipResult force = ThreeSamples();
  force.samples[1].normal_force[1] = std::nextafter(0.75, 0.0);
  EXPECT_NE(SlipTrajectoryHash(force), h);
  SlipResult shorter = ThreeSamples();
  shorter.samples.pop_back();
  EXPECT_NE(SlipTrajectoryHash(shorter), h);
}

}  // namespace
}  // namespace slip

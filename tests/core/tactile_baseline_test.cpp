#include "engine/core/tactile_baseline.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace slip {
namespace {

TactileFrame Frame(double time, uint16_t value) {
  TactileFrame f;
  f.time = time;
  f.s.fill(value);
  f.d = {7, -3};
  return f;
}

TEST(TactileBaselineTest, CollectsTheWantedFramesThenIsReady) {
  TactileBaseline b(3);
  EXPECT_EQ(b.state(), TactileBaseline::State::kCollecting);
  EXPECT_EQ(b.Add(Frame(0.01, 1000)), TactileBaseline::State::kCollecting);
  EXPECT_EQ(b.Add(Frame(0.02, 1001)), TactileBaseline::State::kCollecting);
  EXPECT_FALSE(b.ready());
  EXPECT_EQ(b.baseline().s[0], 0);
  EXPECT_EQ(b.Add(Frame(0.03, 1005)), TactileBaseline::State::kReady);
  EXPECT_TRUE(b.ready());
  EXPECT_EQ(b.frames_added(), 3);
  EXPECT_EQ(b.frames_wanted(), 3);
  // mean 1002 per taxel, the dynamic channel zero, the last frame's time
  for (uint16_t s : b.baseline().s) EXPECT_EQ(s, 1002);
  EXPECT_EQ(b.baseline().d[0], 0);
  EXPECT_EQ(b.baseline().d[1], 0);
  EXPECT_DOUBLE_EQ(b.baseline().time, 0.03);
}

TEST(TactileBaselineTest, RoundsTheMeanPerTaxelHalvesAwayFromZero) {
  TactileBaseline b(2);
  TactileFrame a = Frame(0.0, 1000), c = Frame(0.01, 1000);
  c.s[0] = 1001;   // mean 1000.5 -> 1001
  a.s[1] = 999;    // mean 999.5 -> 1000
  c.s[2] = 1002;   // mean 1001
  a.s[55] = 65535;
  c.s[55] = 65535;
  b.Add(a);
  b.Add(c);
  EXPECT_EQ(b.baseline().s[0], 1001);
  EXPECT_EQ(b.baseline().s[1], 1000);
  EXPECT_EQ(b.baseline().s[2], 1001);
  EXPECT_EQ(b.baseline().s[3], 1000);
  EXPECT_EQ(b.baseline().s[55], 65535);
}

TEST(TactileBaselineTest, IgnoresFramesOnceReadyAndStartsOverOnReset) {
  TactileBaseline b(1);
  b.Add(Frame(0.01, 1010));
  b.Add(Frame(0.02, 3000));
  EXPECT_EQ(b.baseline().s[10], 1010);
  EXPECT_EQ(b.frames_added(), 1);
  b.Reset();
  EXPECT_EQ(b.state(), TactileBaseline::State::kCollecting);
  EXPECT_EQ(b.frames_added(), 0);
  b.Add(Frame(0.03, 1200));
  EXPECT_TRUE(b.ready());
  EXPECT_EQ(b.baseline().s[10], 1200);
}

TEST(TactileBaselineTest, NeedsAtLeastOneFrame) { EXPECT_THROW(TactileBaseline(0), std::invalid_argument); }

}  // namespace
}  // namespace slip

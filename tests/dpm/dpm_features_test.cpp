// The DPM's input features of one frame: static counts above the open-gripper baseline (signed: noise
// below the baseline stays negative), then the two dynamic channels as they are.

#include <gtest/gtest.h>

#include "engine/dpm/dpm_model.h"

namespace slip {
namespace {

TEST(DpmFeaturesTest, StaticCountsAboveTheBaselineThenTheDynamicChannels) {
  TactileFrame baseline, frame;
  for (int i = 0; i < kFrameTaxels; ++i) {
    baseline.s[i] = static_cast<uint16_t>(1000 + i);
    frame.s[i] = static_cast<uint16_t>(1000 + 2 * i);
  }
  frame.s[3] = 990;      // below its baseline of 1003: a negative feature, not a wrapped uint16
  frame.s[55] = 65535;   // the counter's top
  frame.d = {-1234, 567};
  float out[kFrameTaxels + kTactilePads] = {};
  DpmFrameFeatures(frame, baseline, out);
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[10], 10.0f);
  EXPECT_FLOAT_EQ(out[3], -13.0f);
  EXPECT_FLOAT_EQ(out[55], 65535.0f - 1055.0f);
  EXPECT_FLOAT_EQ(out[kFrameTaxels], -1234.0f);
  EXPECT_FLOAT_EQ(out[kFrameTaxels + 1], 567.0f);
}

}  // namespace
}  // namespace slip

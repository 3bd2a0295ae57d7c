// The DPM's input features of one frame.
// taxels: static counts above the open-gripper baseline (signed: noise below the baseline stays
// negative), then the two dynamic channels as they are.
// patch_moments: the dynamic channels, then per pad the normalized second moments and the centroid of
// its pressure image, checked against images whose moments are known by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/dpm/dpm_input.h"
#include "engine/dpm/patch_moments.h"
#include "engine/tactile/taxel_layout.h"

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
  float out[kDpmMaxFeatures] = {};
  ASSERT_EQ(DpmFeatureCount(DpmInput::kTaxels), kFrameTaxels + kTactilePads);
  DpmFrameFeatures(DpmInput::kTaxels, frame, baseline, out);
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[10], 10.0f);
  EXPECT_FLOAT_EQ(out[3], -13.0f);
  EXPECT_FLOAT_EQ(out[55], 65535.0f - 1055.0f);
  EXPECT_FLOAT_EQ(out[kFrameTaxels], -1234.0f);
  EXPECT_FLOAT_EQ(out[kFrameTaxels + 1], 567.0f);
}

// a pad image pressing `counts` on the taxels of one row (along the pad's x) or one column (its y)
std::array<float, kTaxelsPerPad> Line(bool row, int index, float counts) {
  std::array<float, kTaxelsPerPad> image{};
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 4; ++c)
      if ((row && r == index) || (!row && c == index)) image[static_cast<size_t>(r * 4 + c)] = counts;
  return image;
}

TEST(PatchMomentsTest, AStripeAcrossThePadIsFullyAnisotropicAlongX) {
  const PatchMoments m = ComputePatchMoments(Line(true, 3, 50.0f).data());
  EXPECT_DOUBLE_EQ(m.anisotropy_cos, 1.0);   // all spread along x, none along y
  EXPECT_NEAR(m.anisotropy_sin, 0.0, 1e-12);
  EXPECT_NEAR(m.centroid_x, 0.0, 1e-12);
  EXPECT_NEAR(m.centroid_y, 0.0, 1e-12);     // row 3 is the middle of 7
  EXPECT_DOUBLE_EQ(m.total, 200.0);
}

TEST(PatchMomentsTest, AStripeAlongThePadIsFullyAnisotropicAlongYAndSitsOnItsColumn) {
  const PatchMoments m = ComputePatchMoments(Line(false, 0, 20.0f).data());
  EXPECT_DOUBLE_EQ(m.anisotropy_cos, -1.0);
  EXPECT_NEAR(m.anisotropy_sin, 0.0, 1e-12);
  EXPECT_NEAR(m.centroid_x, RobotiqTaxelLayout().centre[0].x() * 1e3, 1e-9);  // column 0 [mm]
  EXPECT_NEAR(m.centroid_x, -8.25, 1e-9);
}

TEST(PatchMomentsTest, ADiagonalPairReadsItsOrientationAndTheShapeNotTheForce) {
  // two taxels on a diagonal: x and y spread equally, fully correlated; sin = 2 m_xy / trace
  std::array<float, kTaxelsPerPad> image{};
  image[2 * 4 + 1] = 40.0f;
  image[3 * 4 + 2] = 40.0f;
  const PatchMoments m = ComputePatchMoments(image.data());
  const TaxelLayout layout = RobotiqTaxelLayout();
  const double dx = (layout.centre[3 * 4 + 2].x() - layout.centre[2 * 4 + 1].x()) * 1e3;
  const double dy = (layout.centre[3 * 4 + 2].y() - layout.centre[2 * 4 + 1].y()) * 1e3;
  EXPECT_NEAR(m.anisotropy_cos, (dx * dx - dy * dy) / (dx * dx + dy * dy), 1e-12);
  EXPECT_NEAR(m.anisotropy_sin, 2.0 * dx * dy / (dx * dx + dy * dy), 1e-12);
  EXPECT_GT(m.anisotropy_sin, 0.9);
  // ten times the force: the same shape
  for (float& v : image) v *= 10.0f;
  const PatchMoments strong = ComputePatchMoments(image.data());
  EXPECT_NEAR(strong.anisotropy_cos, m.anisotropy_cos, 1e-12);
  EXPECT_NEAR(strong.anisotropy_sin, m.anisotropy_sin, 1e-12);
  EXPECT_NEAR(strong.centroid_y, m.centroid_y, 1e-12);
}

TEST(PatchMomentsTest, NoContactAndCountsBelowTheBaselineReadZero) {
  std::array<float, kTaxelsPerPad> image{};
  image.fill(-30.0f);               // noise below the baseline is no pressure
  image[5] = 0.5f;                  // below kPatchMomentsMinTotal in all
  const PatchMoments m = ComputePatchMoments(image.data());
  EXPECT_EQ(m.anisotropy_cos, 0.0);
  EXPECT_EQ(m.anisotropy_sin, 0.0);
  EXPECT_EQ(m.centroid_x, 0.0);
  EXPECT_EQ(m.centroid_y, 0.0);
  // a single pressed taxel: a point, no orientation
  image[5] = 80.0f;
  const PatchMoments point = ComputePatchMoments(image.data());
  EXPECT_EQ(point.anisotropy_cos, 0.0);
  EXPECT_EQ(point.anisotropy_sin, 0.0);
  EXPECT_NEAR(point.centroid_x, RobotiqTaxelLayout().centre[5].x() * 1e3, 1e-9);
}

TEST(DpmFeaturesTest, PatchMomentsAreTheDynamicChannelsThenEachPadsMoments) {
  TactileFrame baseline, frame;
  for (int i = 0; i < kFrameTaxels; ++i) baseline.s[i] = frame.s[i] = 500;
  const auto stripe = Line(true, 3, 60.0f);      // pad 0: across
  const auto column = Line(false, 3, 25.0f);     // pad 1: along, on column 3
  for (int i = 0; i < kTaxelsPerPad; ++i) {
    frame.s[i] = static_cast<uint16_t>(500 + stripe[i]);
    frame.s[kTaxelsPerPad + i] = static_cast<uint16_t>(500 + column[i]);
  }
  frame.d = {-7, 99};
  ASSERT_EQ(DpmFeatureCount(DpmInput::kPatchMoments), 10);
  float out[kDpmMaxFeatures] = {};
  DpmFrameFeatures(DpmInput::kPatchMoments, frame, baseline, out);
  EXPECT_FLOAT_EQ(out[0], -7.0f);
  EXPECT_FLOAT_EQ(out[1], 99.0f);
  EXPECT_FLOAT_EQ(out[2], 1.0f);                 // pad 0 cos
  EXPECT_NEAR(out[3], 0.0f, 1e-6f);              // pad 0 sin
  EXPECT_FLOAT_EQ(out[6], -1.0f);                // pad 1 cos
  EXPECT_FLOAT_EQ(out[8], 8.25f);                // pad 1 centroid x [mm]
  EXPECT_NEAR(out[9], 0.0f, 1e-6f);
}

TEST(DpmInputTest, NamesAndLayoutsRoundTripAndTheFloorsFollowTheUnits) {
  for (DpmInput input : {DpmInput::kTaxels, DpmInput::kPatchMoments}) {
    EXPECT_EQ(DpmInputFromName(DpmInputName(input)), input);
    EXPECT_EQ(DpmInputFromLayout(DpmInputLayout(input)), input);
  }
  EXPECT_FALSE(DpmInputFromName("pixels"));
  EXPECT_FALSE(DpmInputFromLayout("s_minus_baseline[56];counts"));
  EXPECT_EQ(DpmFeatureScaleFloor(DpmInput::kTaxels, 57), 1.0);       // counts
  EXPECT_EQ(DpmFeatureScaleFloor(DpmInput::kPatchMoments, 1), 1.0);  // a dynamic value [counts]
  EXPECT_EQ(DpmFeatureScaleFloor(DpmInput::kPatchMoments, 7), 1.0);  // pad 1 sin [-]
  EXPECT_DOUBLE_EQ(DpmFeatureScaleFloor(DpmInput::kPatchMoments, 8), 5.5);  // pad 1 centroid x [mm]
}

}  // namespace
}  // namespace slip

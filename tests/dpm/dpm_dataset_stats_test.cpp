// The dataset statistics on demonstrations built by hand, whose bins, rotation times and turns are known.

#include "engine/dpm/dpm_dataset_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_file.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

// a demo whose label and true angles are the given degrees, one frame every 10 ms from t = 0.01 s
DpmDemonstration Demo(const std::string& object, const std::vector<double>& label_deg,
                      const std::vector<double>& true_deg) {
  DpmDemonstration d;
  d.object = object;
  for (size_t i = 0; i < label_deg.size(); ++i) {
    d.static_frames.push_back({});
    d.dynamic_frames.push_back({});
    d.label_angle.push_back(label_deg[i] * kDeg);
    d.true_angle.push_back(true_deg[i] * kDeg);
    d.time.push_back(0.01 * static_cast<double>(i + 1));
  }
  return d;
}

DpmDatasetStatsConfig TenBins() {
  DpmDatasetStatsConfig c;
  c.from_deg = 10.0;
  c.to_deg = 20.0;
  c.required_per_bin = 2;
  c.smoothing_bins = 3;
  c.bootstrap_resamples = 0;
  return c;
}

TEST(DpmDatasetStatsTest, CountsEveryFiniteAngleInItsBin) {
  DpmDataset ds;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // label: bin 0 twice, bin 1 once, bin 9 at its upper edge's inside, and four values outside or not finite
  ds.demos.push_back(Demo("a", {10.0, 10.9, 11.5, 19.999, 20.0, 9.99, nan, 300.0},
                          {12.5, 12.5, 12.5, 12.5, 12.5, 12.5, 12.5, 12.5}));
  DpmInMemorySource source(ds);
  const DpmDatasetStats s = ComputeDpmDatasetStats(source, TenBins());
  ASSERT_EQ(s.by_label.counts.size(), 10u);
  const std::vector<int64_t> expected{2, 1, 0, 0, 0, 0, 0, 0, 0, 1};
  EXPECT_EQ(s.by_label.counts, expected);
  EXPECT_EQ(s.by_label.least, 0);
  EXPECT_DOUBLE_EQ(s.by_label.least_at_deg, 12.0);
  EXPECT_EQ(s.by_label.most, 2);
  EXPECT_DOUBLE_EQ(s.by_label.most_at_deg, 10.0);
  EXPECT_EQ(s.by_label.most_over_least, 0.0);  // a bin is empty
  EXPECT_EQ(s.by_label.bins_meeting_required, 1);
  EXPECT_EQ(s.by_label.capped_total, 4);
  // the truth: all eight frames in bin 2
  EXPECT_EQ(s.by_truth.counts[2], 8);
  EXPECT_EQ(s.by_truth.capped_total, 2);
  EXPECT_EQ(s.frames, 8);
}

TEST(DpmDatasetStatsTest, SummariesOfFullBins) {
  DpmDataset ds;
  // counts per bin 3, 2, 4, 5, 2, 6, 3, 3, 3, 7
  const std::vector<int> per_bin{3, 2, 4, 5, 2, 6, 3, 3, 3, 7};
  std::vector<double> angles;
  for (size_t k = 0; k < per_bin.size(); ++k)
    for (int i = 0; i < per_bin[k]; ++i) angles.push_back(10.5 + static_cast<double>(k));
  ds.demos.push_back(Demo("a", angles, angles));
  DpmInMemorySource source(ds);
  DpmDatasetStatsConfig c = TenBins();
  c.required_per_bin = 3;
  const DpmBinCounts b = ComputeDpmDatasetStats(source, c).by_label;
  EXPECT_EQ(b.least, 2);
  EXPECT_DOUBLE_EQ(b.least_at_deg, 11.0);  // the first of the two bins of 2
  EXPECT_EQ(b.most, 7);
  EXPECT_DOUBLE_EQ(b.most_at_deg, 19.0);
  EXPECT_DOUBLE_EQ(b.most_over_least, 3.5);
  EXPECT_EQ(b.bins_meeting_required, 8);
  EXPECT_EQ(b.capped_total, 3 * 8 + 2 * 2);
  // 3-bin centred averages over bins 1..8: 3, 11/3, 11/3, 13/3, 11/3, 4, 3, 13/3: least 3 at bin 1
  EXPECT_DOUBLE_EQ(b.least_smoothed, 3.0);
  EXPECT_DOUBLE_EQ(b.least_smoothed_at_deg, 11.0);
}

TEST(DpmDatasetStatsTest, BootstrapOfIdenticalDemosHasNoSpread) {
  DpmDataset ds;
  for (int k = 0; k < 4; ++k) ds.demos.push_back(Demo("a", {10.5, 11.5, 11.5}, {10.5, 11.5, 11.5}));
  DpmInMemorySource source(ds);
  DpmDatasetStatsConfig c = TenBins();
  c.to_deg = 12.0;
  c.required_per_bin = 4;
  c.bootstrap_resamples = 200;
  const DpmBinBootstrap b = ComputeDpmDatasetStats(source, c).label_bootstrap;
  EXPECT_EQ(b.resamples, 200);
  EXPECT_DOUBLE_EQ(b.least_q05, 4.0);
  EXPECT_DOUBLE_EQ(b.least_median, 4.0);
  EXPECT_DOUBLE_EQ(b.least_q95, 4.0);
  EXPECT_DOUBLE_EQ(b.share_meeting_required, 1.0);
  c.required_per_bin = 5;
  EXPECT_DOUBLE_EQ(ComputeDpmDatasetStats(source, c).label_bootstrap.share_meeting_required, 0.0);
}

TEST(DpmDatasetStatsTest, BootstrapSpreadsWithTheDemosAndRepeatsWithItsSeed) {
  DpmDataset ds;
  // bins 0 / 1: the first demo 2 / 1 samples, the second 0 / 3; the least of a resample of two is 2, unless
  // both picks are the second demo (probability 1/4): then 0
  ds.demos.push_back(Demo("a", {10.5, 10.5, 11.5}, {10.5, 10.5, 11.5}));
  ds.demos.push_back(Demo("a", {11.5, 11.5, 11.5}, {11.5, 11.5, 11.5}));
  DpmInMemorySource source(ds);
  DpmDatasetStatsConfig c = TenBins();
  c.to_deg = 12.0;
  c.bootstrap_resamples = 2000;
  c.seed = 7;
  const DpmBinBootstrap a = ComputeDpmDatasetStats(source, c).label_bootstrap;
  const DpmBinBootstrap again = ComputeDpmDatasetStats(source, c).label_bootstrap;
  EXPECT_EQ(a.least_median, again.least_median);
  EXPECT_EQ(a.share_meeting_required, again.share_meeting_required);
  EXPECT_DOUBLE_EQ(a.least_q05, 0.0);
  EXPECT_DOUBLE_EQ(a.least_q95, 2.0);
  EXPECT_NEAR(a.share_meeting_required, 0.75, 0.04);
}

TEST(DpmDatasetStatsTest, RotationTimeEndsAt180OrAtRest) {
  const std::vector<double> t{0.01, 0.02, 0.03, 0.04, 0.05};
  EXPECT_DOUBLE_EQ(SlipRotationTime(t, {10 * kDeg, 90 * kDeg, 179 * kDeg, 181 * kDeg, 179 * kDeg}, kDeg), 0.04);
  // rests at 172 deg: the first frame within 1 deg of the last
  EXPECT_DOUBLE_EQ(SlipRotationTime(t, {10 * kDeg, 90 * kDeg, 170 * kDeg, 171.5 * kDeg, 172 * kDeg}, kDeg), 0.04);
  EXPECT_DOUBLE_EQ(SlipRotationTime({}, {}, kDeg), 0.0);
}

TEST(DpmDatasetStatsTest, FastestTurnOverItsWindowInsideTheRange) {
  std::vector<double> t, a;
  for (int i = 0; i <= 300; ++i) {  // 100 deg/s from 0 deg, then 200 deg/s from 100 deg (at 1 s)
    t.push_back(0.01 * i);
    a.push_back((i <= 100 ? 1.0 * i : 100.0 + 2.0 * (i - 100)) * kDeg);
  }
  EXPECT_NEAR(FastestTurn(t, a, 0.1, 30 * kDeg, 100 * kDeg) / kDeg, 100.0, 1e-9);
  EXPECT_NEAR(FastestTurn(t, a, 0.1, 30 * kDeg, 170 * kDeg) / kDeg, 200.0, 1e-9);
  EXPECT_EQ(FastestTurn(t, a, 0.1, 600 * kDeg, 700 * kDeg), 0.0);
}

TEST(DpmDatasetStatsTest, PerObjectSlips) {
  DpmDataset ds;
  ds.demos.push_back(Demo("a", {10, 100, 181}, {10, 100, 181}));  // reaches 180 at 0.03 s
  ds.demos.push_back(Demo("b", {10, 170, 172}, {10, 170, 172}));  // rests at 172 from 0.03 s
  ds.demos.push_back(Demo("a", {10, 50, 90, 176, 176}, {10, 50, 90, 176, 176}));  // rests at 176 from 0.04 s
  DpmInMemorySource source(ds);
  const DpmDatasetStats s = ComputeDpmDatasetStats(source, TenBins());
  ASSERT_EQ(s.objects.size(), 2u);
  const DpmObjectSlipStats& a = s.objects[0];
  EXPECT_EQ(a.object, "a");
  EXPECT_EQ(a.timed_from_labels, 0);
  EXPECT_EQ(a.demos, 2);
  EXPECT_EQ(a.frames, 8);
  EXPECT_EQ(a.reached_180, 1);
  EXPECT_DOUBLE_EQ(a.rotation_min_s, 0.03);
  EXPECT_DOUBLE_EQ(a.rotation_max_s, 0.04);
  EXPECT_DOUBLE_EQ(a.rotation_mean_s, 0.035);
  EXPECT_DOUBLE_EQ(a.rest_angle_mean_deg, 176.0);
  EXPECT_EQ(s.objects[1].object, "b");
  EXPECT_DOUBLE_EQ(s.objects[1].rest_angle_mean_deg, 172.0);
  EXPECT_DOUBLE_EQ(s.rotation_mean_s, (0.03 + 0.03 + 0.04) / 3.0);
  EXPECT_EQ(s.demos, 3);
}

TEST(DpmDatasetStatsTest, ALastBinCutShortCountsOnlyBelowTheUpperEdge) {
  DpmDataset ds;
  ds.demos.push_back(Demo("a", {10.5, 10.9, 11.0, 11.2, 11.4}, {10.5, 10.9, 11.0, 11.2, 11.4}));
  DpmInMemorySource source(ds);
  DpmDatasetStatsConfig c = TenBins();
  c.to_deg = 11.3;  // bins [10, 11) and [11, 11.3)
  const DpmBinCounts b = ComputeDpmDatasetStats(source, c).by_label;
  EXPECT_EQ(b.counts, (std::vector<int64_t>{2, 2}));
  // the 3-bin average does not fit two bins: narrowed to one
  EXPECT_DOUBLE_EQ(b.least_smoothed, 2.0);
  EXPECT_DOUBLE_EQ(b.least_smoothed_at_deg, 10.0);
}

TEST(DpmDatasetStatsTest, WithoutTruthTheMotionReadsTheLabels) {
  DpmDataset ds;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ds.demos.push_back(Demo("robot", {10, 100, 172, 172}, {nan, nan, nan, nan}));  // recorded on hardware
  DpmInMemorySource source(ds);
  const DpmDatasetStats s = ComputeDpmDatasetStats(source, TenBins());
  const DpmObjectSlipStats& o = s.objects.at(0);
  EXPECT_EQ(o.timed_from_labels, 1);
  EXPECT_DOUBLE_EQ(o.rotation_mean_s, 0.03);
  EXPECT_DOUBLE_EQ(o.rest_angle_mean_deg, 172.0);
  EXPECT_EQ(o.reached_180, 0);
  EXPECT_EQ(s.by_truth.capped_total, 0);  // no truth to bin
}

TEST(DpmDatasetStatsTest, BadSettingsAndEmptyDatasetsAreConfigErrors) {
  DpmDataset ds;
  DpmInMemorySource empty(ds);
  EXPECT_THROW(ComputeDpmDatasetStats(empty, TenBins()), ConfigError);
  ds.demos.push_back(Demo("a", {10.5}, {10.5}));
  DpmInMemorySource one(ds);
  DpmDatasetStatsConfig c = TenBins();
  c.to_deg = c.from_deg;
  EXPECT_THROW(ComputeDpmDatasetStats(one, c), ConfigError);
  c = TenBins();
  c.smoothing_bins = 2;
  EXPECT_THROW(ComputeDpmDatasetStats(one, c), ConfigError);
  c = TenBins();
  c.bin_deg = 0.0;
  EXPECT_THROW(ComputeDpmDatasetStats(one, c), ConfigError);
}

}  // namespace
}  // namespace slip

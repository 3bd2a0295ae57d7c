#include "engine/dpm/dpm_samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "tests/dpm/dpm_test_data.h"

namespace slip {
namespace {

using testing::RampDemo;

// The balancing as it was written before the streaming reader: every candidate listed in its bin, each full
// bin shuffled and cut. DpmBalance and DpmBalanceAllWindows must choose exactly these examples.
std::vector<DpmSample> ListedBalance(const DpmDataset& dataset, const std::vector<DpmSample>& samples,
                                     const DpmBalanceConfig& c, uint64_t seed) {
  std::map<int, std::vector<DpmSample>> bins;
  for (const DpmSample& s : samples) {
    const double a = dataset.demos[s.demo].label_angle[s.t];
    if (!(a >= c.min_angle && a < c.max_angle)) continue;
    bins[static_cast<int>(std::floor(a / c.bin_width))].push_back(s);
  }
  std::mt19937_64 rng(seed);
  std::vector<DpmSample> out;
  for (auto& [bin, list] : bins) {
    if (static_cast<int>(list.size()) > c.cap_per_bin) {
      std::shuffle(list.begin(), list.end(), rng);
      list.resize(c.cap_per_bin);
    }
    out.insert(out.end(), list.begin(), list.end());
  }
  std::sort(out.begin(), out.end(), [](const DpmSample& a, const DpmSample& b) {
    return a.demo != b.demo ? a.demo < b.demo : a.t < b.t;
  });
  return out;
}

// demos of two objects whose labels crowd some bins far past the cap (ramps, plateaus, noise)
DpmDataset CrowdedDataset(int demos) {
  DpmDataset ds;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < demos; ++i) {
    const double from = 0.1 + 0.5 * u(rng), to = from + 2.8 * u(rng);
    DpmDemonstration d = RampDemo(i % 2 ? "b" : "a", 60 + static_cast<int>(300 * u(rng)), from, to, i);
    for (int t = 0; t < d.frames() / 3; ++t) d.label_angle[t] = 0.4 + 0.001 * u(rng);  // a plateau in one bin
    ds.demos.push_back(std::move(d));
  }
  return ds;
}

TEST(DpmSamples, WindowsStayInsideEachDemonstration) {
  DpmDataset ds;
  ds.demos = {RampDemo("a", 30, 0.0, 1.0, 1), RampDemo("b", 24, 0.0, 1.0, 2), RampDemo("a", 23, 0.0, 1.0, 3)};
  const auto w = DpmAllWindows(ds);
  // t runs from window - 1 to n - horizon: 30 -> 4..10 (7), 24 -> 4..4 (1), 23 -> none
  ASSERT_EQ(w.size(), 8u);
  EXPECT_EQ(w.front(), (DpmSample{0, 4}));
  EXPECT_EQ(w[6], (DpmSample{0, 10}));
  EXPECT_EQ(w[7], (DpmSample{1, 4}));
  for (const DpmSample& s : w) {
    EXPECT_GE(s.t - (kDpmWindow - 1), 0);
    EXPECT_LE(s.t + kDpmHorizon - 1, ds.demos[s.demo].frames() - 1);
  }
  // the targets are the labels of frames t..t+19 of the same demo
  double targets[kDpmHorizon];
  DpmWindowTargets(ds, w[7], false, targets);
  EXPECT_DOUBLE_EQ(targets[0], ds.demos[1].label_angle[4]);
  EXPECT_DOUBLE_EQ(targets[kDpmHorizon - 1], ds.demos[1].label_angle[23]);
  DpmWindowTargets(ds, w[7], true, targets);
  EXPECT_DOUBLE_EQ(targets[0], ds.demos[1].true_angle[4]);
}

TEST(DpmSamples, WindowInputIsThePastFramesNormalized) {
  DpmDataset ds;
  ds.demos = {RampDemo("a", 40, 0.0, 1.0, 1)};
  const DpmFeatureTable features(ds, DpmInput::kTaxels);
  DpmNormalization n;
  n.input_mean.assign(kDpmMaxFeatures, 2.0);
  n.input_scale.assign(kDpmMaxFeatures, 4.0);
  std::vector<float> x(kDpmWindow * kDpmMaxFeatures);
  DpmWindowInput(features, {0, 10}, n, x.data());
  const DpmDemonstration& d = ds.demos[0];
  // first row = frame t-4, static taxels above the demo's baseline, then d
  EXPECT_FLOAT_EQ(x[0], static_cast<float>((d.static_frames[6][0] - d.baseline[0] - 2.0) / 4.0));
  EXPECT_FLOAT_EQ(x[(kDpmWindow - 1) * kDpmMaxFeatures + kFrameTaxels + 1],
                  static_cast<float>((d.dynamic_frames[10][1] - 2.0) / 4.0));
}

TEST(DpmSamples, BalancingCapsBinsAndDropsLowAngles) {
  // demo 0: 500 frames all inside one 1-degree bin (20.x deg); demo 1: a ramp 0..40 deg
  DpmDataset ds;
  ds.demos = {RampDemo("a", 520, 20.2 * M_PI / 180, 20.8 * M_PI / 180, 1), RampDemo("b", 420, 0.0, 40.0 * M_PI / 180, 2)};
  const auto all = DpmAllWindows(ds);
  DpmBalanceConfig c;
  const auto kept = DpmBalance(ds, all, c, 7);
  std::map<int, int> bins;
  for (const DpmSample& s : kept) {
    const double deg = ds.demos[s.demo].label_angle[s.t] * 180 / M_PI;
    EXPECT_GE(deg, 13.0);
    ++bins[static_cast<int>(std::floor(deg))];
  }
  EXPECT_EQ(bins[20], c.cap_per_bin);             // capped (500 + ramp windows in the bin)
  for (const auto& [bin, count] : bins) EXPECT_LE(count, c.cap_per_bin);
  EXPECT_EQ(bins.count(12), 0u);
  // uncapped bins keep every window: the ramp has ~10 windows per degree at 30 deg
  int ramp_30 = 0;
  for (const DpmSample& s : all)
    if (s.demo == 1 && std::floor(ds.demos[1].label_angle[s.t] * 180 / M_PI) == 30) ++ramp_30;
  EXPECT_EQ(bins[30], ramp_30);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end(), [](const DpmSample& a, const DpmSample& b) {
    return a.demo != b.demo ? a.demo < b.demo : a.t < b.t;
  }));
  // seeded: same seed same choice, another seed another choice
  EXPECT_EQ(DpmBalance(ds, all, c, 7), kept);
  EXPECT_NE(DpmBalance(ds, all, c, 8), kept);
}

TEST(DpmSamples, BalancingChoosesWhatTheListedBalancingChose) {
  const DpmDataset ds = CrowdedDataset(60);
  const DpmDatasetIndex index = DpmIndexOf(ds);
  const auto all = DpmAllWindows(ds);
  EXPECT_EQ(DpmCountWindows(index), static_cast<int64_t>(all.size()));
  for (const int cap : {200, 20, 1}) {
    for (const uint64_t seed : {1u, 2u, 99u}) {
      DpmBalanceConfig c;
      c.cap_per_bin = cap;
      const auto reference = ListedBalance(ds, all, c, seed);
      ASSERT_LT(reference.size(), all.size()) << "no bin was capped";
      EXPECT_EQ(DpmBalance(ds, all, c, seed), reference) << cap << " " << seed;
      EXPECT_EQ(DpmBalanceAllWindows(index, c, seed), reference) << cap << " " << seed;
    }
  }
  // a list in another order (candidates enter the bins in list order)
  std::vector<DpmSample> reversed(all.rbegin(), all.rend());
  DpmBalanceConfig c;
  c.cap_per_bin = 30;
  EXPECT_EQ(DpmBalance(ds, reversed, c, 5), ListedBalance(ds, reversed, c, 5));
}

TEST(DpmSamples, PreparedDataFromTheIndexEqualsTheDatasets) {
  const DpmDataset ds = CrowdedDataset(40);
  DpmDataConfig c;
  c.balance.cap_per_bin = 25;
  c.seed = 3;
  const DpmPreparedData a = PrepareDpmData(ds, c), b = PrepareDpmData(DpmIndexOf(ds), c);
  EXPECT_EQ(a.windows, static_cast<int64_t>(DpmAllWindows(ds).size()));
  EXPECT_EQ(a.windows, b.windows);
  EXPECT_EQ(a.balanced, b.balanced);
  EXPECT_EQ(a.split.train_demos, b.split.train_demos);
  EXPECT_EQ(a.split.validation_demos, b.split.validation_demos);
  EXPECT_EQ(a.split.train, b.split.train);
  EXPECT_EQ(a.split.validation, b.split.validation);
  EXPECT_EQ(a.split.test, b.split.test);
  const DpmSplit listed = DpmSplitByDemo(ds, ListedBalance(ds, DpmAllWindows(ds), c.balance, c.seed), c.split,
                                         c.seed ^ 0x5bd1e995ULL);
  EXPECT_EQ(listed.train, b.split.train);
}

TEST(DpmSamples, SplitByDemonstrationIsDisjointAndProportional) {
  DpmDataset ds;
  for (int i = 0; i < 40; ++i) ds.demos.push_back(RampDemo(i % 2 ? "b" : "a", 60, 0.3, 2.0, i));
  const auto samples = DpmBalance(ds, DpmAllWindows(ds), DpmBalanceConfig{}, 1);
  const DpmSplit split = DpmSplitByDemo(ds, samples, DpmSplitConfig{}, 5);
  EXPECT_EQ(split.train_demos.size(), 28u);
  EXPECT_EQ(split.validation_demos.size(), 8u);
  EXPECT_EQ(split.test_demos.size(), 4u);
  std::set<int> train(split.train_demos.begin(), split.train_demos.end());
  std::set<int> val(split.validation_demos.begin(), split.validation_demos.end());
  std::set<int> test(split.test_demos.begin(), split.test_demos.end());
  for (int d = 0; d < 40; ++d) EXPECT_EQ(train.count(d) + val.count(d) + test.count(d), 1u) << d;
  // both objects in every split
  for (const auto* s : {&split.train_demos, &split.validation_demos, &split.test_demos}) {
    int b = 0;
    for (int d : *s) b += d % 2;
    EXPECT_EQ(2 * b, static_cast<int>(s->size()));
  }
  // examples follow their demonstration; none lost
  for (const DpmSample& s : split.train) EXPECT_TRUE(train.count(s.demo));
  for (const DpmSample& s : split.validation) EXPECT_TRUE(val.count(s.demo));
  for (const DpmSample& s : split.test) EXPECT_TRUE(test.count(s.demo));
  EXPECT_EQ(split.train.size() + split.validation.size() + split.test.size(), samples.size());
}

TEST(DpmSamples, NormalizationComesFromTheTrainingExamplesOnly) {
  DpmDataset ds;
  ds.demos = {RampDemo("a", 60, 0.3, 0.5, 1), RampDemo("a", 60, 2.0, 3.0, 2)};
  const DpmFeatureTable features(ds, DpmInput::kTaxels);
  std::vector<DpmSample> train;
  for (const DpmSample& s : DpmAllWindows(ds))
    if (s.demo == 0) train.push_back(s);
  const DpmNormalization n = DpmComputeNormalization(ds, features, train);
  EXPECT_GT(n.target_mean, 0.3);
  EXPECT_LT(n.target_mean, 0.5);  // demo 1 (2..3 rad) does not leak in
  for (double s : n.input_scale) EXPECT_GE(s, 1.0);
}

}  // namespace
}  // namespace slip

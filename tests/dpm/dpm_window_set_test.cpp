#include "engine/dpm/dpm_window_set.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>

#include "engine/core/config_error.h"
#include "tests/dpm/dpm_test_data.h"

namespace slip {
namespace {

using testing::RampDemo;

// an in-memory source that counts how often each demo is read
class CountingSource : public DpmDemoSource {
 public:
  explicit CountingSource(const DpmDataset& ds) : inner_(ds) {}
  const DpmDatasetIndex& index() const override { return inner_.index(); }
  const DpmDemonstration& Demo(int k) override {
    ++reads[k];
    return inner_.Demo(k);
  }
  std::map<int, int> reads;

 private:
  DpmInMemorySource inner_;
};

DpmDataset FourDemos() {
  DpmDataset ds;
  ds.demos = {RampDemo("a", 40, 0.2, 1.0, 1), RampDemo("b", 50, 0.3, 2.0, 2), RampDemo("a", 30, 0.1, 0.9, 3),
              RampDemo("b", 60, 0.5, 3.0, 4)};
  ds.demos[2].baseline[0] = 900;  // another baseline: the features are taken against each demo's own
  return ds;
}

bool SameBits(const float* a, const float* b, size_t n) { return std::memcmp(a, b, n * sizeof(float)) == 0; }

class DpmWindowSetInputs : public ::testing::TestWithParam<DpmInput> {};

TEST_P(DpmWindowSetInputs, GathersTheFeatureTablesWindowsReadingEachDemoOnce) {
  const DpmInput input = GetParam();
  const size_t features = static_cast<size_t>(DpmFeatureCount(input));
  const DpmDataset ds = FourDemos();
  const DpmFeatureTable table(ds, input);
  // lists out of order, sharing demos; demo 2 holds no example
  const std::vector<DpmSample> first = {{3, 30}, {0, 4}, {3, 5}, {1, 20}};
  const std::vector<DpmSample> second = {{1, 30}, {0, 10}, {3, 40}};
  CountingSource source(ds);
  const std::vector<DpmWindowSet> sets = DpmGatherWindows(source, {&first, &second}, input, DpmGatherTargets::kLabelsAndTruth);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].input, input);
  EXPECT_EQ(sets[0].samples, first);
  EXPECT_EQ(sets[1].samples, second);
  EXPECT_EQ(source.reads, (std::map<int, int>{{0, 1}, {1, 1}, {3, 1}}));
  DpmNormalization n;
  n.input_mean.resize(features);
  n.input_scale.resize(features);
  for (size_t i = 0; i < features; ++i) {
    n.input_mean[i] = 3.0 + static_cast<double>(i);
    n.input_scale[i] = 2.0 + 0.5 * static_cast<double>(i);
  }
  std::vector<float> from_set(kDpmWindow * features), from_table(kDpmWindow * features);
  double targets[kDpmHorizon];
  for (size_t l = 0; l < 2; ++l) {
    for (size_t i = 0; i < sets[l].size(); ++i) {
      const DpmSample& s = sets[l].samples[i];
      for (int k = 0; k < kDpmWindow; ++k)
        EXPECT_TRUE(SameBits(sets[l].Frame(i, k), table.Frame(s.demo, s.t - kDpmWindow + 1 + k), features));
      DpmWindowInput(sets[l], i, n, from_set.data());
      DpmWindowInput(table, s, n, from_table.data());
      EXPECT_TRUE(SameBits(from_set.data(), from_table.data(), from_set.size())) << l << " " << i;
      DpmWindowTargets(ds, s, false, targets);
      for (int k = 0; k < kDpmHorizon; ++k) EXPECT_EQ(sets[l].Labels(i)[k], targets[k]);
      DpmWindowTargets(ds, s, true, targets);  // the test data's truth is 0.01 rad off the label
      for (int k = 0; k < kDpmHorizon; ++k) EXPECT_EQ(sets[l].Truths(i)[k], targets[k]);
    }
  }
  // training keeps the labels only
  EXPECT_TRUE(DpmGatherWindows(source, {&first}, input, DpmGatherTargets::kLabels)[0].truths.empty());
}

TEST_P(DpmWindowSetInputs, NormalizationEqualsTheFeatureTables) {
  const DpmInput input = GetParam();
  const DpmDataset ds = FourDemos();
  const DpmFeatureTable table(ds, input);
  std::vector<DpmSample> train;
  for (const DpmSample& s : DpmAllWindows(ds))
    if (s.demo != 1) train.push_back(s);
  DpmInMemorySource source(ds);
  const DpmNormalization a = DpmComputeNormalization(DpmGatherWindows(source, {&train}, input, DpmGatherTargets::kLabels)[0]);
  const DpmNormalization b = DpmComputeNormalization(ds, table, train);
  EXPECT_EQ(a.input_mean, b.input_mean);
  EXPECT_EQ(a.input_scale, b.input_scale);
  EXPECT_EQ(a.target_mean, b.target_mean);
  EXPECT_EQ(a.target_scale, b.target_scale);
  EXPECT_GT(a.target_mean, 0.1);
  ASSERT_EQ(a.input_scale.size(), static_cast<size_t>(DpmFeatureCount(input)));
  for (size_t i = 0; i < a.input_scale.size(); ++i)
    EXPECT_GE(a.input_scale[i], DpmFeatureScaleFloor(input, static_cast<int>(i))) << i;
}

INSTANTIATE_TEST_SUITE_P(BothInputs, DpmWindowSetInputs, ::testing::Values(DpmInput::kTaxels, DpmInput::kPatchMoments),
                         [](const ::testing::TestParamInfo<DpmInput>& p) {
                           return std::string(DpmInputName(p.param));
                         });

TEST(DpmWindowSet, AnExampleOutsideTheDatasetIsAnError) {
  const DpmDataset ds = FourDemos();
  DpmInMemorySource source(ds);
  const std::vector<DpmSample> past_end = {{0, 40 - kDpmHorizon + 1}};
  const std::vector<DpmSample> no_demo = {{4, 10}};
  const std::vector<DpmSample> too_early = {{1, kDpmWindow - 2}};
  for (const auto* list : {&past_end, &no_demo, &too_early})
    EXPECT_THROW(DpmGatherWindows(source, {list}, DpmInput::kTaxels, DpmGatherTargets::kLabels), ConfigError);
}

}  // namespace
}  // namespace slip

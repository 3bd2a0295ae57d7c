#include "engine/dpm/dpm_predictor.h"

#include <gtest/gtest.h>

#include "engine/dpm/dpm_forward.h"
#include "engine/dpm/dpm_weight_file.h"
#include "engine/dpm/dpm_samples.h"
#include "tests/dpm/dpm_test_data.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

TEST(DpmPredictor, StreamsTheWindowAsTheDatasetBuildsIt) {
  testing::TempDir dir;
  const std::string file = dir.Path("m.weights.json");
  WriteDpmWeightFile(file, testing::RandomModel(DpmArchitecture{}));
  const auto model = LoadDpmModel(file);
  DpmPredictor p(model);
  EXPECT_DOUBLE_EQ(p.frame_rate_hz(), 100.0);

  DpmDataset ds;
  ds.demos = {testing::RampDemo("a", 40, 0.2, 2.0, 4)};
  const DpmDemonstration& d = ds.demos[0];
  p.Reset(d.BaselineFrame());
  for (int t = 0; t < kDpmWindow - 1; ++t) {
    p.Push(d.Frame(t));
    EXPECT_FALSE(p.Ready());
  }
  // frames 0..t pushed: the prediction is the window ending at t
  const DpmFeatureTable features(ds, DpmInput::kTaxels);
  DpmForward reference(*model, 1);
  Eigen::MatrixXf window(kDpmMaxFeatures, kDpmWindow);
  std::array<double, kDpmHorizon> expected{};
  for (int t = kDpmWindow - 1; t < 12; ++t) {
    p.Push(d.Frame(t));
    ASSERT_TRUE(p.Ready());
    DpmWindowInput(features, {0, t}, model->normalization, window.data());
    reference.RunTrunk(window);
    reference.Deterministic(expected);
    const auto& got = p.Predict();
    for (int k = 0; k < kDpmHorizon; ++k) EXPECT_NEAR(got[k], expected[k], 1e-6) << t << " " << k;
    const DpmBelief& b = p.Belief(200, 5);
    EXPECT_GT(b.sigma[19], 0.0);
  }
  p.Reset(d.BaselineFrame());
  EXPECT_FALSE(p.Ready());
}

}  // namespace
}  // namespace slip

#include "engine/dpm/dpm_training.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_reader.h"
#include "tests/dpm/dpm_test_data.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

DpmDataset SmallDataset() {
  DpmDataset ds;
  ds.collect_seed = 5;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 24; ++i)
    ds.demos.push_back(testing::RampDemo(i % 2 ? "train_b" : "train_a", 80 + static_cast<int>(120 * u(rng)),
                                         0.1 + 0.3 * u(rng), 1.0 + 2.1 * u(rng), 100 + i));
  return ds;
}

DpmTrainConfig TinyTraining() {
  DpmTrainConfig t;
  t.architecture.lstm_hidden = 8;
  t.architecture.dense1 = 16;
  t.architecture.dense2 = 8;
  t.max_epochs = 3;
  t.threads = 1;
  t.calibration_passes = 20;
  t.data.balance.cap_per_bin = 40;  // some bins full: the seeded choice matters
  return t;
}

// the file through the streaming reader trains exactly as the dataset in memory: same examples, same
// batches, the same losses and weights bit for bit
TEST(DpmTraining, StreamedFromTheFileEqualsInMemory) {
  testing::TempDir dir;
  const DpmDataset ds = SmallDataset();
  WriteDpmDataset(dir.Path("d.h5"), ds);
  const DpmTrainConfig t = TinyTraining();
  const DpmTrainResult a = TrainDpm(ds, t);
  DpmDatasetReader reader(dir.Path("d.h5"));
  const DpmTrainResult b = TrainDpm(reader, t);
  ASSERT_EQ(a.epochs.size(), 3u);
  ASSERT_EQ(b.epochs.size(), a.epochs.size());
  EXPECT_LT(a.data.balanced.size(), static_cast<size_t>(a.data.windows));
  EXPECT_EQ(a.data.balanced, b.data.balanced);
  EXPECT_EQ(a.data.split.train, b.data.split.train);
  for (size_t e = 0; e < a.epochs.size(); ++e) {
    EXPECT_EQ(a.epochs[e].train_loss, b.epochs[e].train_loss) << e;
    EXPECT_EQ(a.epochs[e].validation_loss, b.epochs[e].validation_loss) << e;
  }
  EXPECT_EQ(a.best_epoch, b.best_epoch);
  EXPECT_EQ(a.model.normalization.input_mean, b.model.normalization.input_mean);
  EXPECT_EQ(a.model.normalization.target_scale, b.model.normalization.target_scale);
  EXPECT_TRUE(a.model.dense[2].w == b.model.dense[2].w);
  EXPECT_TRUE(a.model.lstm[0].w_ih == b.model.lstm[0].w_ih);
  EXPECT_EQ(a.model.interval_scale, b.model.interval_scale);
  EXPECT_GT(b.data_seconds, 0.0);
  for (const DpmEpochReport& e : b.epochs) EXPECT_GT(e.epoch_seconds, 0.0);
}

TEST(DpmTraining, LossOnTheValidationWindowsMatchesTheEpochsRecord) {
  const DpmDataset ds = SmallDataset();
  DpmTrainConfig t = TinyTraining();
  t.architecture.dropout = 0.0;
  const DpmTrainResult r = TrainDpm(ds, t);
  DpmInMemorySource source(ds);
  const DpmWindowSet validation = DpmGatherWindows(source, {&r.data.split.validation}, r.model.input, DpmGatherTargets::kLabels)[0];
  double rmse = 0.0;
  const double loss = DpmEvaluateLoss(r.model, validation, &rmse);
  // the Eigen forward pass against LibTorch's: the same loss to float precision
  const DpmEpochReport& best = r.epochs[r.best_epoch - 1];
  EXPECT_NEAR(loss, best.validation_loss, 1e-4 + 1e-3 * best.validation_loss);
  EXPECT_NEAR(rmse, best.validation_rmse, 1e-3);
}

TEST(DpmTraining, TooFewExamplesIsAConfigError) {
  DpmDataset ds;
  ds.demos = {testing::RampDemo("a", 30, 0.0, 0.1, 1)};  // every label below 13 deg
  EXPECT_THROW(TrainDpm(ds, TinyTraining()), ConfigError);
}

}  // namespace
}  // namespace slip

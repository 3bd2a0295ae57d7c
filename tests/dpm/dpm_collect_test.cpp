#include "engine/dpm/dpm_collect.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_file.h"
#include "engine/dpm/dpm_model_archive.h"
#include "engine/dpm/dpm_predictor.h"
#include "engine/dpm/dpm_weight_file.h"
#include "engine/dpm/dpm_training.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

DpmCollectConfig TinyCollect(int jobs) {
  DpmCollectConfig c;
  c.demos = 4;
  c.objects = {"train_b"};
  c.openings = {{"train_b", 9}};
  c.seed = 11;
  c.jobs = jobs;
  return c;
}

TEST(DpmCollect, DemonstrationsDoNotDependOnTheThreadCount) {
  const DpmCollectResult one = CollectDemonstrations(TinyCollect(1));
  const DpmCollectResult two = CollectDemonstrations(TinyCollect(2));
  ASSERT_EQ(one.demos.size(), 4u);
  ASSERT_EQ(two.demos.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one.demos[i].seed, DpmDemoSeed(11, static_cast<int>(i)));
    EXPECT_EQ(one.demos[i].seed, two.demos[i].seed);
    EXPECT_EQ(one.demos[i].static_frames, two.demos[i].static_frames);
    EXPECT_EQ(one.demos[i].true_angle, two.demos[i].true_angle);
  }
  // and so does the file, byte for byte (no HDF5 modification times)
  testing::TempDir dir;
  auto bytes = [&](const DpmCollectResult& r, const std::string& name) {
    DpmDataset ds;
    ds.demos = r.demos;
    WriteDpmDataset(dir.Path(name), ds);
    std::ifstream in(dir.Path(name), std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes(one, "one.h5"), bytes(two, "two.h5"));
  // each demo varies (seeded) and records until past 180 deg, at 100 Hz, with its own baseline
  EXPECT_NE(one.demos[0].grasp_offset, one.demos[1].grasp_offset);
  for (const DpmDemonstration& d : one.demos) {
    EXPECT_EQ(d.opening_units, 9);
    ASSERT_GT(d.frames(), 50);
    EXPECT_NEAR(d.time[1] - d.time[0], 0.01, 1e-9);
    if (d.time_to_180 >= 0.0) {
      EXPECT_GT(d.true_angle.back(), M_PI);
      EXPECT_LT(d.true_angle[d.frames() - 2], M_PI);
    }
    // the baseline: pads unloaded, ~1000 counts, below the loaded frames' mean
    double base = 0.0, loaded = 0.0;
    for (int i = 0; i < kFrameTaxels; ++i) {
      base += d.baseline[i];
      loaded += d.static_frames[0][i];
    }
    EXPECT_NEAR(base / kFrameTaxels, 1000.0, 10.0);
    EXPECT_GT(loaded, base);
  }
}

TEST(DpmCollect, UnknownObjectIsAConfigError) {
  DpmCollectConfig c = TinyCollect(1);
  c.objects = {"no_such_object"};
  EXPECT_THROW(CollectDemonstrations(c), ConfigError);
}

// collect -> HDF5 -> train (tiny) -> model file -> streaming prediction
TEST(DpmEndToEnd, CollectTrainPredict) {
  testing::TempDir dir;
  DpmCollectConfig c = TinyCollect(2);
  c.demos = 6;
  DpmDataset ds;
  ds.collect_seed = c.seed;
  ds.demos = CollectDemonstrations(c).demos;
  WriteDpmDataset(dir.Path("d.h5"), ds);
  const DpmDataset back = ReadDpmDataset(dir.Path("d.h5"));

  DpmTrainConfig t;
  t.architecture.lstm_hidden = 8;
  t.architecture.dense1 = 16;
  t.architecture.dense2 = 8;
  t.max_epochs = 3;
  const DpmTrainResult r = TrainDpm(back, t);
  ASSERT_EQ(r.epochs.size(), 3u);
  EXPECT_LT(r.epochs.back().train_loss, r.epochs.front().train_loss);
  EXPECT_FALSE(r.data.split.test_demos.empty());
  SaveDpmModel(dir.Path("m.pt"), r.model);

  DpmPredictor p(LoadDpmModel(dir.Path("m.pt")));
  const DpmDemonstration& d = back.demos[r.data.split.test_demos[0]];
  p.Reset(d.BaselineFrame());
  for (int i = 0; i < d.frames() - kDpmHorizon; ++i) {
    p.Push(d.Frame(i));
    if (!p.Ready()) continue;
    const auto& v = p.Predict();
    for (double a : v) {
      ASSERT_TRUE(std::isfinite(a));
      ASSERT_GT(a, -M_PI);
      ASSERT_LT(a, 2.0 * M_PI);
    }
  }
}

}  // namespace
}  // namespace slip

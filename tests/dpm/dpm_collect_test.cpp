#include "engine/dpm/dpm_collect.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "controllers/common/free_slip_controller.h"
#include "engine/core/config_error.h"
#include "engine/dpm/dpm_dataset_file.h"
#include "engine/dpm/dpm_sharded_collect.h"
#include "engine/dpm/dpm_model_archive.h"
#include "engine/dpm/dpm_predictor.h"
#include "engine/dpm/dpm_weight_file.h"
#include "engine/dpm/dpm_training.h"
#include "tests/support/scripted_robot.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

// collect in simulation as the CLI does (blocks, merged into a file), read back
DpmDataset Collect(const DpmCollectConfig& c, const std::string& path) {
  CollectDemonstrationsToFile(c, path, scale::ShardedRunOptions{});
  return ReadDpmDataset(path);
}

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
  testing::TempDir dir;
  const DpmDataset one = Collect(TinyCollect(1), dir.Path("one.h5"));
  const DpmDataset two = Collect(TinyCollect(2), dir.Path("two.h5"));
  ASSERT_EQ(one.demos.size(), 4u);
  ASSERT_EQ(two.demos.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(one.demos[i].seed, DpmDemoSeed(11, static_cast<int>(i)));
    EXPECT_EQ(one.demos[i].seed, two.demos[i].seed);
    EXPECT_EQ(one.demos[i].static_frames, two.demos[i].static_frames);
    EXPECT_EQ(one.demos[i].true_angle, two.demos[i].true_angle);
  }
  // and so does the file, byte for byte (no HDF5 modification times)
  auto bytes = [&](const std::string& name) {
    std::ifstream in(dir.Path(name), std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes("one.h5"), bytes("two.h5"));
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

// a recorded label stream, as on hardware: an in-hand angle from its own zero, no truth
class ScriptedLabels final : public DpmLabelSource {
 public:
  DpmLabel Read(const Observation& obs) override {
    const double slip = std::max(0.0, obs.time - 1.5);
    return {0.3 + 2.0 * slip * slip};
  }
};

// a 2F-85 that holds the object from 0.1 s (gPO 200), pads pressed, the wrist at the slope from 1.1 s
std::vector<Observation> GraspScript(int ticks) {
  return testing_support::MakeScript(ticks, 100.0, [](int, Observation& o) {
    const bool grasped = o.time >= 0.1;
    o.gripper.g_act = 1;
    o.gripper.g_gto = 1;
    o.gripper.g_obj = grasped ? 2 : 0;
    o.gripper.g_po = grasped ? 200 : 3;
    if (grasped) o.tactile.s.fill(1100);
    o.tool_rotation = o.time >= 1.1 ? 10.0 * M_PI / 180.0 : 0.0;
  });
}

TEST(DpmCollect, RecordsADemonstrationFromAScriptedRobotAndALabelStream) {
  testing_support::ScriptedRobot robot(GraspScript(600));
  FreeSlipConfig procedure;
  procedure.grasp.open_units = 9;
  FreeSlipController controller(procedure);
  ScriptedLabels labels;
  DpmDemonstration info;
  info.object = "scripted";
  const DpmRecording r = RecordDemonstration(robot, controller, labels, DpmRecordConfig{}, info);
  ASSERT_FALSE(r.failed) << r.failure;
  // the procedure reached the robot as register writes and the slope
  const std::vector<Command>& sent = robot.commands();
  ASSERT_FALSE(sent.empty());
  EXPECT_TRUE(sent[0].gripper_write);
  EXPECT_EQ(sent[0].gripper_position, 255);
  bool opened = false, sloped = false;
  for (const Command& c : sent) {
    opened = opened || (c.gripper_write && c.gripper_position == 200 - 9 && c.gripper_speed == 0);
    sloped = sloped || (c.arm_mode == ArmMode::kToolRotation && std::abs(c.tool_rotation - 10.0 * M_PI / 180.0) < 1e-12);
  }
  EXPECT_TRUE(opened);
  EXPECT_TRUE(sloped);
  // recorded from the slope: 100 Hz frames, labels from the slip pose (a still object reads the 10 deg
  // slope), until the label passes 180 deg; no truth on this robot
  const DpmDemonstration& d = r.demo;
  EXPECT_EQ(d.object, "scripted");
  ASSERT_GT(d.frames(), 20);
  EXPECT_NEAR(d.time[0], 0.01, 1e-9);
  EXPECT_NEAR(d.time[1] - d.time[0], 0.01, 1e-9);
  EXPECT_NEAR(d.label_angle[0], 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_GE(d.label_angle.back(), M_PI);
  EXPECT_LT(d.label_angle[d.frames() - 2], M_PI);
  EXPECT_NEAR(d.time_to_180, d.time.back(), 1e-12);
  EXPECT_TRUE(std::isnan(d.true_angle.back()));
  EXPECT_EQ(d.static_frames.back()[0], 1100);
  EXPECT_EQ(d.baseline[0], 1000);
}

// a label stream that turns to 2.5 rad (143 deg) and stays: the object comes to rest short of 180 deg
class RestingLabels final : public DpmLabelSource {
 public:
  DpmLabel Read(const Observation& obs) override {
    const double slip = std::clamp(obs.time - 1.5, 0.0, 1.0);
    return {0.3 + 2.2 * slip};
  }
};

TEST(DpmCollect, ADemonstrationThatComesToRestKeepsOnlyRestSecondsOfTheRest) {
  FreeSlipConfig procedure;
  procedure.grasp.open_units = 9;
  auto record = [&](double rest_seconds) {
    testing_support::ScriptedRobot robot(GraspScript(800));
    FreeSlipController controller(procedure);
    RestingLabels labels;
    DpmRecordConfig config;
    config.rest_seconds = rest_seconds;
    return RecordDemonstration(robot, controller, labels, config);
  };
  const DpmRecording all = record(-1.0);
  const DpmRecording trimmed = record(0.3);
  ASSERT_FALSE(all.failed) << all.failure;
  ASSERT_FALSE(trimmed.failed) << trimmed.failure;
  EXPECT_TRUE(all.stalled);
  EXPECT_EQ(all.rest_frames_dropped, 0);
  // the label stops moving 2.5 s into the script: 0.3 s of rest are kept, the rest of the stall window goes
  const DpmDemonstration& d = trimmed.demo;
  ASSERT_GT(trimmed.rest_frames_dropped, 50);
  EXPECT_EQ(d.frames() + trimmed.rest_frames_dropped, all.demo.frames());
  EXPECT_EQ(d.label_angle.size(), d.time.size());
  EXPECT_EQ(d.static_frames.size(), d.time.size());
  // the label reaches 1 deg of its rest 2.49 s into the script: the last frame farther is where the slip ended
  double stopped = 0.0;
  for (int i = 0; i < all.demo.frames(); ++i)
    if (std::abs(all.demo.label_angle[i] - all.demo.label_angle.back()) > M_PI / 180.0) stopped = all.demo.time[i];
  EXPECT_NEAR(d.time.back(), stopped + 0.3, 0.01 + 1e-9);
  EXPECT_GT(d.time.back(), stopped + 0.29);
  EXPECT_NEAR(d.label_angle.back(), all.demo.label_angle.back(), 1e-12);
  // a demonstration that passes 180 deg keeps every frame
  testing_support::ScriptedRobot robot(GraspScript(600));
  FreeSlipController controller(procedure);
  ScriptedLabels passing;
  const DpmRecording turned = RecordDemonstration(robot, controller, passing, DpmRecordConfig{});
  EXPECT_EQ(turned.rest_frames_dropped, 0);
  EXPECT_GE(turned.demo.label_angle.back(), M_PI);
}

TEST(DpmCollect, ARobotFailureOrAnAbortedProcedureIsAFailedRecording) {
  testing_support::ScriptedRobot robot(GraspScript(600));
  robot.FailAtRead(50, "scripted link lost");
  FreeSlipController controller(FreeSlipConfig{});
  ScriptedLabels labels;
  const DpmRecording lost = RecordDemonstration(robot, controller, labels, DpmRecordConfig{});
  EXPECT_TRUE(lost.failed);
  EXPECT_EQ(lost.failure, "scripted link lost");
  // the gripper never reports the object: the procedure aborts after its grasp timeout
  testing_support::ScriptedRobot empty(testing_support::MakeScript(600));
  const DpmRecording aborted = RecordDemonstration(empty, controller, labels, DpmRecordConfig{});
  EXPECT_TRUE(aborted.failed);
  EXPECT_TRUE(aborted.demo.time.empty());
}

TEST(DpmCollect, UnknownObjectIsAConfigError) {
  DpmCollectConfig c = TinyCollect(1);
  c.objects = {"no_such_object"};
  testing::TempDir dir;
  EXPECT_THROW(Collect(c, dir.Path("x.h5")), ConfigError);
}

// collect -> HDF5 -> train (tiny) -> model file -> streaming prediction
TEST(DpmEndToEnd, CollectTrainPredict) {
  testing::TempDir dir;
  DpmCollectConfig c = TinyCollect(2);
  c.demos = 6;
  const DpmDataset back = Collect(c, dir.Path("d.h5"));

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

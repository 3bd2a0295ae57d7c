// Every scene in scenes/ loads and runs a little simulated time headless without failing, and
// a scene run is bit-for-bit repeatable.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "controllers/builtin_controllers.h"
#include "engine/scenario/experiment_scene.h"
#include "engine/scenario/scene_run.h"
#include "engine/scenario/slip_procedure.h"
#include "tests/controllers/test_dpm_models.h"
#include "slip_build_info.h"

namespace slip {
namespace {

std::vector<std::string> AllScenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(SLIP_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SceneSmokeTest, EverySceneRunsAFewSimulatedSeconds) {
  const auto scenes = AllScenes();
  ASSERT_FALSE(scenes.empty());
  for (const std::string& file : scenes) {
    SCOPED_TRACE(file);
    SceneConfig config = LoadScene(file);
    if (config.experiment) {
      // a controlled experiment: its own controller, a random in-memory DPM instead of a trained file
      if (config.controller->params.count("model"))
        config.controller->params["model"] = testing::RegisterRandomDpmModel("memory:smoke");
      ExperimentConfig c = ExperimentConfigFromScene(config);
      c.robot.duration = std::min(c.robot.duration, 2.0);
      Experiment e(c, BuiltinControllers());
      const ExperimentMetrics m = e.Run();
      EXPECT_TRUE(std::isfinite(m.final_angle));
      if (c.faults) {
        // a fault scene shows its fault within the smoke run: the episode ends failed with the reason
        EXPECT_TRUE(m.failed);
        EXPECT_FALSE(m.failure.empty());
        EXPECT_LT(m.duration, c.robot.duration);
        continue;
      }
      EXPECT_FALSE(m.failed) << m.failure;
      EXPECT_NEAR(m.duration, c.robot.duration, 1e-9);
      continue;
    }
    if (config.slip) {
      config.slip->seconds = 0.5;
      const SlipResult r = RunSlip(SlipRigFromScene(config), SlipProcedureFromScene(config));
      EXPECT_FALSE(r.failed) << r.failure;
      EXPECT_TRUE(r.validated);
      EXPECT_EQ(r.samples.size(), 50u);
      continue;
    }
    config.duration = std::min(config.duration, 0.5);
    SceneRun run(config);
    const RunSummary s = run.Run();
    EXPECT_FALSE(s.failed) << s.failure;
    EXPECT_NEAR(s.sim_time, config.duration, 1e-9);
  }
}

TEST(SceneSmokeTest, ArmHoldKeepsTheObjectInTheGraspWhileTheArmMoves) {
  SceneRun run(LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/basics/basics_arm_hold.yaml"));
  const RunSummary s = run.Run();
  ASSERT_FALSE(s.failed) << s.failure;
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_LT(s.objects[0].slip_distance, 0.5e-3);                   // [m]
  EXPECT_LT(std::abs(s.objects[0].rotation_in_grasp), 1.0 * M_PI / 180.0);
  EXPECT_NEAR(s.objects[0].pad_normal_force[0], 60.0, 3.0);        // the commanded grip force per finger
  EXPECT_NEAR(s.objects[0].pad_normal_force[1], 60.0, 3.0);
  EXPECT_NEAR(s.final_joints[0], 15.1324 * M_PI / 180.0, 1e-4);    // the base reached its target
  EXPECT_LT(s.max_tracking_error, 1e-3);
}

TEST(SceneSmokeTest, TwoRunsGiveTheSameTrajectoryHash) {
  SceneConfig config = LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/basics/basics_arm_hold.yaml");
  config.duration = 0.4;
  const uint64_t a = SceneRun(config).Run().trajectory_hash;
  const uint64_t b = SceneRun(config).Run().trajectory_hash;
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace slip

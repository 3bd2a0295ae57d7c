// ScenePlayer: slip scenes as no-stop experiments, controller and target changes restart the
// episode (a new world), plain scenes step their physics; every kind makes draw items and a camera.

#include "engine/render/scene_player.h"

#include <gtest/gtest.h>

#include "engine/core/config_error.h"
#include "engine/render/null_renderer.h"
#include "slip_build_info.h"

namespace slip {
namespace {

SceneConfig SlipScene(double seconds) {
  SceneConfig s = LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/slip/slip_train_b.yaml");
  s.slip->seconds = seconds;
  return s;
}

TEST(ScenePlayer, SlipSceneRunsAsAnExperimentThatNeverStops) {
  const SceneConfig slip = SlipScene(0.3);
  const SceneConfig e = SlipSceneAsExperiment(slip);
  ASSERT_TRUE(e.experiment);
  EXPECT_FALSE(e.slip);
  EXPECT_EQ(e.experiment->object_urdf, slip.slip->object_urdf);
  EXPECT_EQ(e.experiment->open_units, slip.slip->opening_units);
  EXPECT_DOUBLE_EQ(e.experiment->slope, slip.slip->slope);
  EXPECT_EQ(e.controller->name, "free_slip");

  ScenePlayer player(slip);
  EXPECT_TRUE(player.free_slip());
  ASSERT_NE(player.experiment(), nullptr);
  EXPECT_DOUBLE_EQ(player.tick(), 0.01);
  int steps = 0;
  while (player.Step()) ++steps;
  EXPECT_TRUE(player.finished());
  EXPECT_NEAR(player.time(), player.duration(), 0.011);
  EXPECT_LT(player.experiment()->Metrics().stop_time, 0.0);  // nothing stopped the slip
  EXPECT_FALSE(player.Step());
  EXPECT_GT(steps, 100);
}

TEST(ScenePlayer, ControllerAndTargetChangesRestartTheEpisode) {
  ScenePlayer player(SlipScene(0.2));
  for (int i = 0; i < 20; ++i) player.Step();
  const int g = player.generation();
  player.SetController("oracle_stopper", ControllerParams());
  EXPECT_EQ(player.generation(), g + 1);
  EXPECT_FALSE(player.free_slip());
  EXPECT_EQ(player.experiment()->config().controller, "oracle_stopper");
  EXPECT_DOUBLE_EQ(player.time(), 0.0);
  player.SetTarget(60.0 * M_PI / 180.0);
  EXPECT_EQ(player.generation(), g + 2);
  EXPECT_NEAR(player.experiment_config()->target, 60.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(player.experiment()->config().controller, "oracle_stopper");
  // an unknown controller is refused and the running one stays
  EXPECT_THROW(player.SetController("no_such_controller", ControllerParams()), ConfigError);
  EXPECT_EQ(player.experiment()->config().controller, "oracle_stopper");
  player.Reset();
  EXPECT_EQ(player.generation(), g + 4);
}

TEST(ScenePlayer, LiveSwapKeepsTheEpisodeRunning) {
  ScenePlayer player(SlipScene(0.2));
  for (int i = 0; i < 20; ++i) player.Step();
  const int g = player.generation();
  const double t = player.time();
  player.SwapControllerLive("timed_stopper", ControllerParams({{"close_after_s", "1.5"}}, "test"));
  EXPECT_EQ(player.generation(), g);
  EXPECT_DOUBLE_EQ(player.time(), t);
  EXPECT_FALSE(player.free_slip());
  ASSERT_TRUE(player.Step());
  EXPECT_GT(player.time(), t);
  // to or from the oracle needs a restart: refused, the episode goes on
  EXPECT_THROW(player.SwapControllerLive("oracle_stopper", ControllerParams()), ConfigError);
  EXPECT_EQ(player.experiment()->config().controller, "timed_stopper");
}

TEST(ScenePlayer, EveryKindDrawsItsBodiesAndFramesThem) {
  NullRenderer renderer;
  ScenePlayer slip(SlipScene(0.1));
  const auto slip_items = slip.MakeAdapter(renderer);
  EXPECT_GT(slip_items->visual_count(), 15);  // the kinematic UR5 included
  const OrbitCamera grasp = slip.Camera("grasp");
  const Eigen::AlignedBox3d object = slip_items->BodyBounds(slip.world(), slip.object_body());
  EXPECT_LT((grasp.target - object.center()).norm(), 0.1);
  EXPECT_THROW(slip.Camera("upside_down"), ConfigError);

  ScenePlayer plain(LoadScene(std::string(SLIP_SOURCE_DIR) + "/scenes/basics/basics_arm_hold.yaml"));
  EXPECT_EQ(plain.experiment(), nullptr);
  EXPECT_DOUBLE_EQ(plain.tick(), plain.scene().world.dt);
  ASSERT_TRUE(plain.Step());
  EXPECT_NEAR(plain.time(), plain.scene().world.dt, 1e-12);
  EXPECT_GT(plain.MakeAdapter(renderer)->visual_count(), 10);
  const OrbitCamera overview = plain.Camera("overview");
  EXPECT_GT(overview.distance, 0.4);
  EXPECT_THROW(plain.SetController("oracle_stopper", ControllerParams()), ConfigError);
}

}  // namespace
}  // namespace slip

// The viewer's plumbing without a window: scenes open with the chosen object and target, a learned
// controller without its model falls back to the oracle with a note, and the keyboard mode's keys
// reach the keyboard controller (G grasps, Down opens a unit, S gives the slope).

#include "engine/render/viewer/viewer.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "engine/render/viewer/viewer_state.h"
#include "slip_build_info.h"

namespace slip::viewer {
namespace {

const std::string kStop = std::string(SLIP_SOURCE_DIR) + "/scenes/stop/stop_train_b.yaml";

ViewerState State() {
  ViewerState s;
  s.objects = {"train_a", "train_b", "object_3"};
  s.controllers = {"dpm_stopper", "keyboard", "oracle_stopper", "timed_stopper"};
  s.options.model = "/nonexistent/model.pt";
  return s;
}

TEST(Viewer, OpensTheSceneWithTheChosenObjectAndTarget) {
  ViewerState s = State();
  s.object_index = 0;  // train_a
  s.target_deg = 60.0f;
  OpenScene(s, kStop);
  ASSERT_NE(s.player, nullptr);
  EXPECT_EQ(s.object, "train_a");
  EXPECT_NEAR(s.player->experiment_config()->target, 60.0 * M_PI / 180.0, 1e-9);
  // no model at /nonexistent: the oracle runs and the HUD says why
  EXPECT_EQ(s.player->experiment()->config().controller, "oracle_stopper");
  EXPECT_NE(s.message.find("oracle_stopper instead"), std::string::npos) << s.message;
}

TEST(Viewer, KeyboardKeysDriveTheKeyboardController) {
  ViewerState s = State();
  OpenScene(s, kStop);
  EXPECT_FALSE(KeyboardKey(s, GLFW_KEY_G));  // not the keyboard controller yet
  ChooseController(s, "keyboard");
  ASSERT_EQ(s.player->experiment()->config().controller, "keyboard") << s.message;
  auto run = [&](int ticks) {
    for (int i = 0; i < ticks; ++i) s.player->Step();
  };
  run(5);
  const int open = s.player->experiment()->observation().gripper.g_po;
  ASSERT_TRUE(KeyboardKey(s, GLFW_KEY_G));  // grasp: close fully
  run(80);
  const int closed = s.player->experiment()->observation().gripper.g_po;
  EXPECT_GT(closed, open + 5);  // the fingers start on the object; full force presses the pads in
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(KeyboardKey(s, GLFW_KEY_DOWN));  // open three units
  run(50);
  EXPECT_EQ(s.player->experiment()->observation().gripper.g_pr, closed - 3);
  ASSERT_TRUE(KeyboardKey(s, GLFW_KEY_S));  // the initial slope
  run(50);
  EXPECT_GT(s.player->experiment()->observation().tool_rotation, 5.0 * M_PI / 180.0);
  EXPECT_FALSE(KeyboardKey(s, GLFW_KEY_Q));  // not a keyboard-mode key
}

}  // namespace
}  // namespace slip::viewer

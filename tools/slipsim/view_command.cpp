#include "tools/slipsim/view_command.h"

#include <memory>

#include "engine/render/viewer/viewer.h"

namespace slip::cli {

void AddViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view",
      "Watch a scene in a window with a HUD (tactile heat maps, angle with the DPM's prediction and band): "
      "orbit (drag), pan (right drag), zoom (wheel); space pause, . step, R reset, 1/2/3 framings, F follow, "
      "P screenshot, H HUD, Esc quit; keyboard controller: G grasp, Down/Up open/close a unit, Left/Right wrist, "
      "S slope");
  auto o = std::make_shared<ViewerOptions>();
  cmd->add_option("scene", o->scene, "Scene file (default scenes/stop/stop_train_b.yaml)");
  cmd->add_option("--model", o->model, "DPM model file for dpm_stopper and the dynamic controllers");
  cmd->add_option("--width", o->width, "Window width [px]");
  cmd->add_option("--height", o->height, "Window height [px]");
  cmd->add_option("--samples", o->samples, "MSAA samples (default: 4 on a GPU, 0 on Mesa llvmpipe)");
  cmd->add_option("--speed", o->speed, "Simulated seconds per wall second, 0.1..1 (slow motion below 1)");
  cmd->add_flag("--paused", o->paused, "Start paused");
  cmd->add_flag("--no-hud", [o](int64_t) { o->hud = false; }, "Start without the HUD (H toggles it)");
  cmd->add_option("--frames", o->frames, "Draw N frames (1/30 s of wall time each), then exit (for tests)");
  cmd->add_option("--screenshot", o->screenshot, "Write the last frame (or each P) to this PNG");
  cmd->callback([o] { RunViewer(*o); });
}

}  // namespace slip::cli

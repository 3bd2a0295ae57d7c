#include "tools/slipsim/view_command.h"

#include <memory>
#include <string>

#include "engine/core/config_error.h"
#include "tools/slipsim/object_options.h"
#ifdef SLIP_HAS_VIEWER
#include "engine/render/viewer/viewer.h"
#endif

namespace slip::cli {

void AddViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view",
      "Watch a scene in a window with a HUD (tactile heat maps, angle with the DPM's prediction and band): "
      "orbit (drag), pan (right drag), zoom (wheel); space pause, . step, R reset, 1/2/3 framings, F follow, "
      "P screenshot, H HUD, Esc quit; keyboard controller: G grasp, Down/Up open/close a unit, Left/Right wrist, "
      "S slope");
#ifndef SLIP_HAS_VIEWER
  // a build without OpenGL (SLIP_RENDER_GL=OFF): the command exists and says so
  struct ViewerOptions {
    std::string scene, model, screenshot;
    int width = 0, height = 0, samples = 0, frames = 0, belief_passes = 0;
    double speed = 1.0;
    bool paused = false, hud = true;
  };
#endif
  auto o = std::make_shared<ViewerOptions>();
  cmd->add_option("scene", o->scene, "Scene file (default scenes/stop/stop_train_b.yaml)");
  cmd->add_option("--model", o->model, "DPM model file for dpm_stopper and the dynamic controllers");
  cmd->add_option("--belief-passes", o->belief_passes,
                  "MC-dropout passes per frame for dpm_stopper's 95 % band in the HUD (default 50, 0 = none)");
  cmd->add_option("--width", o->width, "Window width [px]");
  cmd->add_option("--height", o->height, "Window height [px]");
  cmd->add_option("--samples", o->samples, "MSAA samples, 0 = none (default: 4 on a GPU, none on Mesa llvmpipe, where it costs 3x)");
  cmd->add_option("--speed", o->speed, "Simulated seconds per wall second, 0.1..1 (slow motion below 1)");
  cmd->add_flag("--paused", o->paused, "Start paused");
  cmd->add_flag("--no-hud", [o](int64_t) { o->hud = false; }, "Start without the HUD (H toggles it)");
  cmd->add_option("--frames", o->frames, "Draw N frames (1/30 s of wall time each), then exit (for tests)");
  cmd->add_option("--screenshot", o->screenshot, "Write the last frame (or each P) to this PNG");
  AddObjectDefaultsOptions(cmd);
#ifdef SLIP_HAS_VIEWER
  cmd->callback([o] { RunViewer(*o); });
#else
  cmd->callback([] { throw ConfigError("view: this slipsim was built without OpenGL (configure with -DSLIP_RENDER_GL=ON)"); });
#endif
}

}  // namespace slip::cli

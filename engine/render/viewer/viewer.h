#pragma once
// `slipsim view`: an interactive window on a scene (GLFW + OpenGL 3.3 + a Dear ImGui HUD).
// Mouse: left drag orbits, right (or shift + left) drag pans, the wheel zooms. Keys: space pause,
// . single step, R reset, 1/2/3 camera framings, F follow the hand, P screenshot, Esc quit;
// with the keyboard controller: Up/Down close/open one unit, Left/Right turn the wrist, S the
// initial slope, G close fully (grasp).

#include <string>

namespace slip {

struct ViewerOptions {
  std::string scene;               // scene file; empty = scenes/stop/stop_train_b.yaml
  std::string model;               // DPM model file for the learned controllers (else the scene's)
  int belief_passes = 50;          // MC-dropout passes per frame for dpm_stopper's band (0 = no band)
  int width = 1400, height = 860;  // [px] window
  int samples = -1;                // MSAA samples (0 or 1 = none); -1 = 4 on a GPU, none on llvmpipe
  int frames = 0;                  // > 0: draw this many frames, then exit (tests, screenshots)
  std::string screenshot;          // PNG written after the last frame (with --frames) or on P
  double speed = 1.0;              // simulated seconds per wall second, 0.1..1
  bool paused = false;
  bool hud = true;
};

/// Runs the viewer until the window closes (or `frames` are drawn). Throws ConfigError when no
/// window can be opened or the scene is bad.
void RunViewer(const ViewerOptions& options);

}  // namespace slip

#pragma once
// What the viewer's loop and its HUD share (private to the viewer).

#include <memory>
#include <string>
#include <vector>

#include "engine/render/camera.h"
#include "engine/render/scene_player.h"
#include "engine/render/viewer/viewer.h"

namespace slip::viewer {

/// One finished episode, for the results table (the person's offset next to the DPM's).
struct EpisodeResult {
  std::string scene, object, controller;
  double target = 0.0;       // [rad]
  double final_angle = 0.0;  // [rad]
  double offset = 0.0;       // [rad]
  bool stopped = false;      // the controller commanded a stop
};

struct ViewerState {
  ViewerOptions options;
  std::vector<std::string> scenes;       // scene files offered in the drop-down
  int scene_index = 0;
  std::vector<std::string> objects;      // bundled object ids
  int object_index = -1;                 // -1 = the scene's own
  std::vector<std::string> controllers;  // registry names
  int controller_index = 0;
  float target_deg = 90.0f;

  std::unique_ptr<ScenePlayer> player;
  std::string scene_file;
  std::string object;                    // the scene's object id or file
  std::string model;                     // DPM model for the learned controllers ("" = none known)
  std::vector<EpisodeResult> results;
  bool recorded_episode = false;         // this episode's result is in `results`
  bool swap_live = false;                // controller changes swap between ticks instead of restarting

  OrbitCamera camera;
  std::string framing = "grasp";
  bool follow = true;                    // the camera's target follows the hand
  Eigen::Vector3d follow_offset = Eigen::Vector3d::Zero();  // panned away from the hand [m]

  bool paused = false;
  bool step_once = false;
  float speed = 1.0f;                    // x0.1 .. x1
  double sim_budget = 0.0;               // [s] simulated time owed to the wall clock
  double real_time_factor = 0.0;         // achieved, smoothed
  std::string message;                   // last error or note, shown in the HUD
  bool screenshot_now = false;
};

/// Loads `file` with the chosen object and target into a new player (keeps the old one on error).
void OpenScene(ViewerState& s, const std::string& file);
/// Restarts with the controller picked in the drop-down.
void ChooseController(ViewerState& s, const std::string& name);
/// Frames the camera on the scene again.
void ResetCamera(ViewerState& s);
/// Sends a key of the keyboard mode to the keyboard controller (if it runs); false otherwise.
bool KeyboardKey(ViewerState& s, int glfw_key);
/// The HUD windows (ImGui, between NewFrame and Render).
void DrawHud(ViewerState& s);

}  // namespace slip::viewer

#include "engine/render/viewer/viewer.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <optional>
#include <thread>

#include "controllers/builtin_controllers.h"
#include "controllers/keyboard/keyboard_controller.h"
#include "engine/core/config_error.h"
#include "engine/render/glfw_window.h"
#include "engine/render/viewer/viewer_state.h"
#include "engine/scenario/calibration.h"
#include "engine/scenario/experiment_scene.h"
#include "slip_build_info.h"

namespace slip {
namespace viewer {
namespace {

constexpr double kMaxFrameSim = 0.25;      // [s] simulated per frame at most (keeps real time down to 4 frames/s)
constexpr double kMaxStepWall = 0.05;      // [s] wall time spent stepping per frame at most

bool NeedsModel(const std::string& controller) {
  return controller == "dpm_stopper" || controller == "centrifugal_whip" || controller == "hold_orientation";
}

std::vector<std::string> FindScenes(const std::string& first) {
  // the bundled scenes (and the one given), sorted
  std::vector<std::string> scenes;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(SLIP_SOURCE_DIR) + "/scenes", ec))
    if (e.path().extension() == ".yaml") scenes.push_back(e.path().string());
  std::sort(scenes.begin(), scenes.end());
  if (!first.empty()) {
    const std::string abs = std::filesystem::absolute(first).lexically_normal().string();
    if (std::find(scenes.begin(), scenes.end(), abs) == scenes.end()) scenes.insert(scenes.begin(), abs);
  }
  return scenes;
}

}  // namespace

void OpenScene(ViewerState& s, const std::string& file) {
  // what kind of scene, then the object, target and model overrides it takes
  const SceneConfig plain = LoadScene(file);
  std::vector<std::string> overrides;
  const std::string object = s.object_index >= 0 ? s.objects[s.object_index] : "";
  // the object's calibrated opening, at the step it holds for (at another, loading the scene says why not)
  const auto calibrated = [&]() -> std::optional<int> {
    const std::optional<int> units = BundledOpeningUnits(object);
    return units && CalibratedStepMismatch(plain.world.dt) ? std::nullopt : units;
  };
  if (plain.experiment) {
    if (!object.empty()) {
      overrides.push_back("experiment.object=" + object);
      if (const auto n = calibrated()) overrides.push_back("experiment.grasp.open_units=" + std::to_string(*n));
    }
    overrides.push_back("experiment.target_deg=" + std::to_string(s.target_deg));
    if (!s.options.model.empty() && plain.controller && NeedsModel(plain.controller->name))
      overrides.push_back("controller.params.model=" + s.options.model);
    if (s.options.belief_passes > 0 && plain.controller && plain.controller->name == "dpm_stopper" &&
        !plain.controller->params.count("belief_passes"))
      overrides.push_back("controller.params.belief_passes=" + std::to_string(s.options.belief_passes));
  } else if (plain.slip && !object.empty()) {
    overrides.push_back("slip.object=" + object);
    if (const auto n = calibrated()) overrides.push_back("slip.open_units=" + std::to_string(*n));
  }
  const SceneConfig scene = LoadScene(file, overrides);
  std::unique_ptr<ScenePlayer> player;
  try {
    player = std::make_unique<ScenePlayer>(scene);
    s.message.clear();
  } catch (const ConfigError& e) {
    // a learned controller without its model: show the scene with the oracle baseline and say why
    if (!scene.controller || !NeedsModel(scene.controller->name)) throw;
    SceneConfig fallback = scene;
    fallback.controller = ControllerSceneConfig{"oracle_stopper", {}};
    player = std::make_unique<ScenePlayer>(fallback);
    s.message = std::string(e.what()) + "\nrunning oracle_stopper instead: train a model (tools/run reproduce) or "
                "pass --model FILE";
  }
  s.player = std::move(player);
  s.scene_file = file;
  s.object = scene.experiment ? scene.experiment->object
                              : scene.slip ? std::filesystem::path(scene.slip->object_urdf).stem().string() : "";
  if (const ExperimentConfig* c = s.player->experiment_config()) {
    if (s.model.empty() && c->params.Has("model")) s.model = c->params.Text("model", "");
    const auto it = std::find(s.controllers.begin(), s.controllers.end(), c->controller);
    s.controller_index = it == s.controllers.end() ? 0 : static_cast<int>(it - s.controllers.begin());
  }
  s.recorded_episode = false;
  s.sim_budget = 0.0;
  ResetCamera(s);
}

void ChooseController(ViewerState& s, const std::string& name) {
  ControllerParams params({}, "viewer");
  if (NeedsModel(name) && !s.model.empty()) params.Set("model", s.model);
  if (name == "dpm_stopper" && s.options.belief_passes > 0)
    params.Set("belief_passes", std::to_string(s.options.belief_passes));
  try {
    if (s.swap_live) {
      s.player->SwapControllerLive(name, params);
    } else {
      s.player->SetController(name, params);
      s.recorded_episode = false;
    }
    s.message.clear();
  } catch (const ConfigError& e) {
    s.message = e.what();
  }
}

void ResetCamera(ViewerState& s) {
  s.camera = s.player->Camera(s.framing);
  s.follow_offset.setZero();
}

bool KeyboardKey(ViewerState& s, int key) {
  Experiment* e = s.player->experiment();
  if (!e) return false;
  // the keyboard controller's event queue is thread-safe
  auto* keyboard = dynamic_cast<KeyboardController*>(&e->controller());
  if (!keyboard) return false;
  switch (key) {
    case GLFW_KEY_UP: return keyboard->Push(KeyboardEvent::kCloseUnit);
    case GLFW_KEY_DOWN: return keyboard->Push(KeyboardEvent::kOpenUnit);
    case GLFW_KEY_RIGHT: return keyboard->Push(KeyboardEvent::kTurnPlus);
    case GLFW_KEY_LEFT: return keyboard->Push(KeyboardEvent::kTurnMinus);
    case GLFW_KEY_S: return keyboard->Push(KeyboardEvent::kSlope);
    case GLFW_KEY_G: return keyboard->Push(KeyboardEvent::kCloseFully);
    default: return false;
  }
}

namespace {

void HandleInput(ViewerState& s, GlfwWindow& window) {
  const ImGuiIO& io = ImGui::GetIO();
  int fb_w = 0, fb_h = 0;
  window.FramebufferSize(&fb_w, &fb_h);
  if (!io.WantCaptureMouse) {
    const bool pan = io.MouseDown[1] || io.MouseDown[2] || (io.MouseDown[0] && io.KeyShift);
    if (pan && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
      const Eigen::Vector3d before = s.camera.target;
      s.camera.Pan(io.MouseDelta.x, io.MouseDelta.y, fb_h);
      s.follow_offset += s.camera.target - before;
    } else if (io.MouseDown[0]) {
      s.camera.Orbit(io.MouseDelta.x, io.MouseDelta.y);
    }
    if (io.MouseWheel != 0.0f) s.camera.Zoom(io.MouseWheel);
  }
  if (io.WantCaptureKeyboard) return;
  for (int key : {GLFW_KEY_UP, GLFW_KEY_DOWN, GLFW_KEY_LEFT, GLFW_KEY_RIGHT, GLFW_KEY_S, GLFW_KEY_G})
    if (ImGui::IsKeyPressed(key, false)) KeyboardKey(s, key);
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) s.paused = !s.paused;
  if (ImGui::IsKeyPressed(GLFW_KEY_PERIOD)) s.step_once = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) {
    s.player->Reset();
    s.recorded_episode = false;
  }
  const char* framings[] = {"grasp", "side", "overview"};
  for (int i = 0; i < 3; ++i)
    if (ImGui::IsKeyPressed(GLFW_KEY_1 + i, false)) {
      s.framing = framings[i];
      ResetCamera(s);
    }
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) s.follow = !s.follow;
  if (ImGui::IsKeyPressed(GLFW_KEY_P, false)) s.screenshot_now = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_H, false)) s.options.hud = !s.options.hud;
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) window.RequestClose();
}

// steps the simulation by the wall time that passed times the speed (or one tick when asked)
void Advance(ViewerState& s, double wall_dt) {
  ScenePlayer& p = *s.player;
  const double t_before = p.time();
  const auto start = std::chrono::steady_clock::now();
  if (s.step_once) {
    p.Step();
    s.step_once = false;
  } else if (!s.paused) {
    s.sim_budget = std::min(s.sim_budget + wall_dt * s.speed, kMaxFrameSim);
    while (s.sim_budget >= p.tick() && !p.finished()) {
      p.Step();
      s.sim_budget -= p.tick();
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > kMaxStepWall) break;
    }
  }
  if (wall_dt > 0.0) s.real_time_factor = 0.9 * s.real_time_factor + 0.1 * (p.time() - t_before) / wall_dt;
  // a finished episode goes into the results table once
  const Experiment* e = p.experiment();
  if (e && p.finished() && !s.recorded_episode && !p.free_slip()) {
    const ExperimentMetrics m = e->Metrics();
    s.results.push_back({p.scene().name, s.object, m.controller, p.experiment_config()->target, m.final_angle,
                         m.offset, m.stop_time >= 0.0});
    s.recorded_episode = true;
  }
}

}  // namespace
}  // namespace viewer

void RunViewer(const ViewerOptions& options) {
  using namespace viewer;
  ViewerState s;
  s.options = options;
  s.paused = options.paused;
  s.speed = static_cast<float>(std::clamp(options.speed, 0.1, 1.0));
  s.objects = {"train_a", "train_b", "object_3", "object_4", "object_5", "object_6", "object_7", "object_8"};
  s.controllers = BuiltinControllers().Names();
  s.model = options.model;
  const std::string first =
      options.scene.empty() ? std::string(SLIP_SOURCE_DIR) + "/scenes/stop/stop_train_b.yaml" : options.scene;
  s.scenes = FindScenes(first);
  const std::string first_abs = std::filesystem::absolute(first).lexically_normal().string();
  s.scene_index = static_cast<int>(std::find(s.scenes.begin(), s.scenes.end(), first_abs) - s.scenes.begin());
  OpenScene(s, first);  // a bad scene throws before a window opens

  // MSAA costs a software renderer (Mesa llvmpipe) three times the frame: none there unless asked
  auto window = std::make_unique<GlfwWindow>(options.width, options.height, "slipsim view", true);
  auto renderer = window->CreateRenderer(options.samples < 0 ? 4 : options.samples);
  if (options.samples < 0 && renderer->Describe().find("llvmpipe") != std::string::npos) {
    renderer.reset();
    renderer = window->CreateRenderer(1);
  }
  window->SetVsync(true);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(window->native_handle()), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  std::unique_ptr<WorldRenderAdapter> adapter;
  int generation = -1;
  std::vector<DrawItem> items;
  auto last = std::chrono::steady_clock::now();
  const auto started = last;
  const double sim_started = s.player->time();
  int frame = 0;
  for (; !window->ShouldClose() && (options.frames <= 0 || frame < options.frames); ++frame) {
    window->PollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    HandleInput(s, *window);
    const auto now = std::chrono::steady_clock::now();
    const double wall_dt = std::chrono::duration<double>(now - last).count();
    last = now;
    Advance(s, wall_dt);
    if (s.player->generation() != generation) {
      adapter = s.player->MakeAdapter(*renderer);
      generation = s.player->generation();
    }
    if (s.follow && s.framing != "overview") s.camera.target = s.player->Camera(s.framing).target + s.follow_offset;

    // the scene, then the HUD over it
    int fb_w = 0, fb_h = 0;
    window->FramebufferSize(&fb_w, &fb_h);
    if (fb_w > 0 && fb_h > 0) {
      RenderView view;
      view.width = fb_w;
      view.height = fb_h;
      view.view = s.camera.ViewMatrix().cast<float>();
      view.projection = s.camera.ProjectionMatrix(static_cast<double>(fb_w) / fb_h).cast<float>();
      view.eye = s.camera.Eye().cast<float>();
      adapter->Collect(s.player->world(), items);
      renderer->Draw(view, items);
    }
    if (s.options.hud) DrawHud(s);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    const bool last_frame = options.frames > 0 && frame + 1 == options.frames;
    if (s.screenshot_now || (last_frame && !options.screenshot.empty())) {
      const std::string file = options.screenshot.empty() ? "slipsim_view.png" : options.screenshot;
      Image image;
      renderer->ReadPixels(image);
      WritePng(image, file, 6);
      s.message = "screenshot: " + file;
      s.screenshot_now = false;
    }
    window->SwapBuffers();
    // without vsync (e.g. under Xvfb) do not spin faster than 60 frames per second
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
    if (options.frames <= 0 && spent < 1.0 / 60) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / 60 - spent));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "view: %d frames in %.1f s (%.1f frames/s), %.2f s simulated (%.2fx real time), %s\n", frame,
               wall, frame / std::max(wall, 1e-9), s.player->time() - sim_started,
               (s.player->time() - sim_started) / std::max(wall, 1e-9), renderer->Describe().c_str());
  adapter.reset();
  renderer.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

}  // namespace slip

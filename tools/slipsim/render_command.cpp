#include "tools/slipsim/render_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/config_error.h"
#include "engine/render/frame_recorder.h"
#include "engine/render/scene_player.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/progress_line.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

struct RenderOptions {
  std::string scene, out, backend = "auto", framing = "grasp";
  std::vector<std::string> set;
  double fps = 30.0, seconds = -1.0;
  int width = 1280, height = 720, samples = 0, strip = 0, strip_width = 2400;
  double yaw_deg = NAN, pitch_deg = NAN, distance = NAN;
  bool no_video = false, no_png = false, no_labels = false, json = false, fixed_camera = false;
};

double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// the frame's caption: scene, time, angle and target, controller phase
std::string Caption(const ScenePlayer& player) {
  std::string text = fmt::format("{}  t {:5.2f} s", player.scene().name, player.time());
  if (const Experiment* e = player.experiment(); e && !e->record().empty()) {
    const ExperimentSample& s = e->record().back();
    text += fmt::format("  angle {:6.1f} deg", s.angle * kRadToDeg);
    if (!player.free_slip())
      text += fmt::format("  target {:.0f} deg  {}", player.experiment_config()->target * kRadToDeg, e->config().controller);
    text += fmt::format("  [{}]", ControllerPhaseName(s.phase));
  }
  return text;
}

void Render(const RenderOptions& o) {
  // the scene, the renderer, the camera, the recorder
  SceneConfig scene = LoadScene(o.scene, o.set);
  if (o.seconds > 0.0) {
    if (scene.slip) scene.slip->seconds = o.seconds;
    if (scene.experiment) scene.experiment->duration = o.seconds;
    scene.duration = o.seconds;
  }
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) throw ConfigError("--fps: must be in (0, 1000]");
  ScenePlayer player(scene);
  auto renderer = CreateHeadlessRenderer(o.backend, o.width, o.height, o.samples);
  auto adapter = player.MakeAdapter(*renderer);
  // the camera follows the hand (its framing made again each frame) unless told to stay
  auto camera_now = [&] {
    OrbitCamera camera = player.Camera(o.framing);
    if (!std::isnan(o.yaw_deg)) camera.yaw = o.yaw_deg / kRadToDeg;
    if (!std::isnan(o.pitch_deg)) camera.pitch = o.pitch_deg / kRadToDeg;
    if (!std::isnan(o.distance)) camera.distance = o.distance;
    return camera;
  };
  const OrbitCamera fixed_camera = camera_now();
  RenderView view;
  view.width = o.width;
  view.height = o.height;
  auto aim = [&](const OrbitCamera& camera) {
    view.view = camera.ViewMatrix().cast<float>();
    view.projection = camera.ProjectionMatrix(static_cast<double>(o.width) / o.height).cast<float>();
    view.eye = camera.Eye().cast<float>();
  };
  aim(fixed_camera);

  FrameRecorderConfig rc;
  rc.folder = o.out;
  rc.fps = o.fps;
  rc.png = !o.no_png;
  rc.video = !o.no_video;
  rc.video_name = scene.name.empty() ? "video" : scene.name;
  rc.strip_frames = o.strip;
  rc.strip_width = o.strip_width;
  FrameRecorder recorder(rc);

  // simulate; a frame every 1 / fps of simulated time
  const auto t_start = std::chrono::steady_clock::now();
  double render_seconds = 0.0, slope_time = -1.0, next_frame = 0.0;
  std::vector<DrawItem> items;
  Image image;
  std::vector<std::pair<double, double>> angles;  // (time, angle) per frame, for the strip labels
  int frames = 0;
  const int total = static_cast<int>(std::floor(player.duration() * o.fps)) + 1;
  ProgressLine progress;
  auto grab = [&] {
    const auto t = std::chrono::steady_clock::now();
    if (!o.fixed_camera) aim(camera_now());
    adapter->Collect(player.world(), items);
    renderer->Draw(view, items);
    renderer->ReadPixels(image);
    render_seconds += Since(t);
    if (!o.no_labels) DrawLabel(image, 12, 12, Caption(player), o.height >= 600 ? 2 : 1);
    const Experiment* e = player.experiment();
    const double angle = e && !e->record().empty() ? e->record().back().angle : NAN;
    angles.emplace_back(player.time(), angle);
    recorder.Add(image, player.time(), "");
    ++frames;
    progress.Update("render", std::min(frames, total), total, "frames");
  };
  grab();
  next_frame = 1.0 / o.fps;
  for (bool more = true; more;) {
    more = player.Step();
    // the strip starts when the wrist starts its initial slope (phase "slope", or "slip" for
    // controllers without a slope phase)
    if (const Experiment* e = player.experiment(); e && slope_time < 0.0 && !e->record().empty()) {
      if (SlopeCommanded(e->record().back().phase)) slope_time = player.time();
    }
    if (player.time() + 1e-9 >= next_frame) {
      grab();
      next_frame += 1.0 / o.fps;
    }
  }
  progress.Finish();

  // the strip: from the slope (if any) to the end, labelled with time since the slope and angle
  auto label = [&](double t) {
    double angle = NAN;
    for (const auto& [ft, fa] : angles)
      if (std::abs(ft - t) < 1e-9) angle = fa;
    const double t0 = slope_time >= 0.0 ? slope_time : 0.0;
    return std::isnan(angle) ? fmt::format("t {:.2f} s", t - t0) : fmt::format("t {:.2f} s  {:.0f} deg", t - t0, angle * kRadToDeg);
  };
  // a stopped object: end the strip a little after the stop, when it has settled
  double strip_end = player.time();
  if (const Experiment* e = player.experiment(); e && !player.free_slip()) {
    const double stop = e->Metrics().stop_time;
    if (stop >= 0.0) strip_end = std::min(strip_end, stop + 0.5 * std::max(0.0, stop - slope_time) + 0.5);
  }
  const FrameRecorderSummary summary = recorder.Finish(slope_time, strip_end, label);
  const double wall = Since(t_start);
  const double per_frame_ms = frames ? 1e3 * render_seconds / frames : 0.0;

  if (o.json) {
    nlohmann::json j{{"scene", scene.name},
                     {"out", o.out},
                     {"frames", frames},
                     {"fps", o.fps},
                     {"width", o.width},
                     {"height", o.height},
                     {"renderer", renderer->Describe()},
                     {"sim_seconds", player.time()},
                     {"wall_seconds", wall},
                     {"render_ms_per_frame", per_frame_ms},
                     {"png_ms_per_frame", frames ? 1e3 * summary.png_seconds / frames : 0.0},
                     {"first_png", summary.first_png},
                     {"video", summary.video},
                     {"video_note", summary.video_note},
                     {"strip", summary.strip}};
    if (const Experiment* e = player.experiment(); e && !player.free_slip()) {
      const ExperimentMetrics m = e->Metrics();
      j["controller"] = m.controller;
      j["final_angle_deg"] = m.final_angle * kRadToDeg;
      j["offset_deg"] = m.offset * kRadToDeg;
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("rendered {} frames of {} ({}x{}, {:.0f} fps, {:.2f} s simulated) in {:.1f} s: {:.1f} ms per frame to "
             "draw and read back\n",
             frames, scene.name, o.width, o.height, o.fps, player.time(), wall, per_frame_ms);
  fmt::print("renderer: {}\n", renderer->Describe());
  if (!summary.first_png.empty()) fmt::print("frames: {}/frame_%05d.png\n", o.out);
  if (!summary.video.empty()) fmt::print("video: {}\n", summary.video);
  if (!summary.video_note.empty()) fmt::print("video: {}\n", summary.video_note);
  if (!summary.strip.empty()) fmt::print("strip: {}\n", summary.strip);
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render",
      "Render a scene headless (EGL; Mesa llvmpipe works without a GPU): PNG frames, an MP4 when ffmpeg is "
      "installed, and a strip of N frames from the slope to the end (--frames-strip N)");
  auto o = std::make_shared<RenderOptions>();
  cmd->add_option("scene", o->scene, "Scene file (YAML, see scenes/README.md)")->required();
  cmd->add_option("--out", o->out, "Output folder (created): frame_00000.png..., SCENE.mp4, strip.png")->required();
  cmd->add_option("--fps", o->fps, "Frames per simulated second (default 30)");
  cmd->add_option("--width", o->width, "Frame width [px] (default 1280)");
  cmd->add_option("--height", o->height, "Frame height [px] (default 720)");
  cmd->add_option("--seconds", o->seconds, "Override the episode length [s] (slip scenes: the free slip)");
  cmd->add_option("--frames-strip", o->strip,
                  "Compose N frames evenly spaced from the initial slope to the end into strip.png (0 = none)");
  cmd->add_option("--strip-width", o->strip_width, "Widest strip [px]; frames are scaled down to fit (default 2400)");
  cmd->add_option("--set", o->set, "Override a scene key: dotted.key=value (YAML value), repeatable");
  cmd->add_option("--camera", o->framing, "Framing: grasp (along the grasp axis), side, overview (default grasp)");
  cmd->add_option("--yaw-deg", o->yaw_deg, "Camera azimuth about world z [deg] (overrides the framing's)");
  cmd->add_option("--pitch-deg", o->pitch_deg, "Camera elevation [deg]");
  cmd->add_option("--distance-m", o->distance, "Camera distance from its target [m]");
  cmd->add_flag("--fixed-camera", o->fixed_camera, "Keep the first frame's camera (default: follow the hand)");
  cmd->add_option("--backend", o->backend, "egl, null (no drawing) or auto (egl, else null with a warning)");
  cmd->add_option("--samples", o->samples, "MSAA samples (default 0 = none: the strip is smoothed by its downscale anyway; 4 looks better, 3x slower on llvmpipe)");
  cmd->add_flag("--no-video", o->no_video, "Do not write the MP4");
  cmd->add_flag("--no-png", o->no_png, "Do not write the PNG frames (video and strip only)");
  cmd->add_flag("--no-labels", o->no_labels, "No caption on the frames");
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] { Render(*o); });
}

}  // namespace slip::cli

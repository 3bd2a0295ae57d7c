#include "engine/render/scene_player.h"

#include <cmath>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/render/rig_camera.h"
#include "engine/render/null_renderer.h"
#include "engine/scenario/experiment_scene.h"

namespace slip {
namespace {
constexpr double kSlipGraspTime = 2.0;  // [s] the grasp procedure before the slope, about
}  // namespace

SceneConfig SlipSceneAsExperiment(const SceneConfig& slip_scene) {
  SceneConfig s = slip_scene;
  const SlipSceneConfig& slip = *slip_scene.slip;
  ExperimentSceneConfig e;
  e.object = slip.object_urdf;
  e.object_urdf = slip.object_urdf;
  e.open_units = slip.opening_units;
  if (!e.open_units && slip.grip_force)
    ThrowConfigError({slip_scene.file, 0, "key", "grip_force_n"}, "the viewer runs slip scenes by register openings",
                     "give open_units instead");
  e.slope = slip.slope;
  e.duration = slip.seconds + kSlipGraspTime;
  e.sensor_file = slip.sensor_file;
  s.experiment = e;
  s.controller = ControllerSceneConfig{"free_slip", {}};
  s.slip.reset();
  return s;
}

ScenePlayer::ScenePlayer(const SceneConfig& scene)
    : scene_(scene.slip ? SlipSceneAsExperiment(scene) : scene), free_slip_(scene.slip.has_value()) {
  if (scene_.experiment) experiment_config_ = ExperimentConfigFromScene(scene_);
  Build();
}

ScenePlayer::~ScenePlayer() = default;

void ScenePlayer::Build() {
  experiment_.reset();
  run_.reset();
  if (scene_.experiment) {
    experiment_ = std::make_unique<Experiment>(experiment_config_, BuiltinControllers());
    tick_ = 1.0 / experiment_config_.robot.tick_rate_hz;
  } else {
    run_ = std::make_unique<SceneRun>(scene_);
    tick_ = scene_.world.dt;
  }
  ++generation_;
}

void ScenePlayer::Reset() { Build(); }

void ScenePlayer::SetController(const std::string& name, const ControllerParams& params) {
  if (!experiment_) ThrowConfigError({scene_.file, 0, "", ""}, "no controller in this scene", "open an experiment or slip scene");
  ExperimentConfig previous = experiment_config_;
  experiment_config_.controller = name;
  experiment_config_.params = params;
  free_slip_ = false;
  // the task stays offered (the scene's target, opening and slope)
  for (const char* key : {"target_deg", "slope_deg", "rate_hz", "open_units"})
    if (previous.params.Has(key) && !params.Has(key)) experiment_config_.params.Offer(key, previous.params.Text(key, ""));
  try {
    Build();
  } catch (...) {
    experiment_config_ = previous;
    Build();
    throw;
  }
}

void ScenePlayer::SwapControllerLive(const std::string& name, const ControllerParams& params) {
  if (!experiment_) ThrowConfigError({scene_.file, 0, "", ""}, "no controller in this scene", "open an experiment or slip scene");
  ControllerParams offered = params;
  for (const char* key : {"target_deg", "slope_deg", "rate_hz", "open_units"})
    if (experiment_config_.params.Has(key) && !params.Has(key))
      offered.Offer(key, experiment_config_.params.Text(key, ""));
  experiment_->SwapController(name, offered);
  experiment_config_.controller = name;
  experiment_config_.params = offered;
  free_slip_ = false;
}

void ScenePlayer::SetTarget(double target) {
  if (!experiment_) return;
  experiment_config_.target = target;
  ControllerParams params(experiment_config_.params.values(), experiment_config_.params.source());
  params.Set("target_deg", std::to_string(target * 180.0 / M_PI));
  experiment_config_.params = params;
  Build();
}

bool ScenePlayer::Step() {
  if (finished()) return false;
  if (experiment_) return experiment_->StepControl();
  return run_->Step() == StepStatus::kOk && !finished();
}

double ScenePlayer::time() const { return experiment_ ? experiment_->time() : run_->world().time(); }

double ScenePlayer::duration() const {
  return experiment_ ? experiment_config_.robot.duration : scene_.duration;
}

bool ScenePlayer::finished() const {
  if (experiment_) return experiment_->finished();
  return run_->world().failed() || run_->world().time() + 0.5 * tick_ >= scene_.duration;
}

const World& ScenePlayer::world() const { return experiment_ ? experiment_->rig().world() : run_->world(); }

std::unique_ptr<WorldRenderAdapter> ScenePlayer::MakeAdapter(Renderer& renderer) const {
  if (experiment_) return MakeRigRenderAdapter(experiment_->rig(), renderer);
  return std::make_unique<WorldRenderAdapter>(run_->world(), renderer);
}

int ScenePlayer::object_body() const {
  if (experiment_) return experiment_->rig().object_body();
  return run_->object_bodies().empty() ? -1 : run_->object_bodies().front();
}

OrbitCamera ScenePlayer::Camera(const std::string& framing) const {
  if (experiment_) return RigCamera(experiment_->rig(), framing);
  // plain scenes: look at the box around everything from the front, a little from above
  NullRenderer null;
  const Eigen::AlignedBox3d box = WorldRenderAdapter(run_->world(), null).SceneBounds(run_->world());
  OrbitCamera c;
  c.target = box.isEmpty() ? Eigen::Vector3d(0, 0, 0.3) : box.center();
  c.yaw = 0.8;
  c.pitch = 0.35;
  c.distance = box.isEmpty() ? 2.0 : std::max(0.5, 1.3 * box.sizes().norm());
  return c;
}

}  // namespace slip

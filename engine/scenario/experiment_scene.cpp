#include "engine/scenario/experiment_scene.h"

#include <filesystem>
#include <algorithm>
#include <map>
#include <sstream>

#include "engine/core/config_error.h"
#include "engine/scenario/calibration.h"
#include "engine/tactile/tactile_settings_loader.h"

namespace slip {
namespace {

std::string Text(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

std::optional<int> BundledOpeningUnits(const std::string& object_id) {
  return ActiveCalibration().OpeningUnits(object_id);
}

ExperimentConfig ExperimentConfigFromScene(const SceneConfig& scene) {
  if (!scene.experiment || !scene.controller)
    throw ConfigError(scene.file + ": not a controlled experiment (no 'experiment' block)");
  const ExperimentSceneConfig& e = *scene.experiment;
  ExperimentConfig c;
  // the rig: world, object, latency, sensor
  SlipRigConfig& rig = c.robot.rig;
  rig.world = scene.world;
  rig.seed = scene.seed;
  rig.object_urdf = e.object_urdf;
  rig.object_tilt = e.object_tilt;
  if (!e.sensor_file.empty()) rig.tactile = LoadTactileSettings(e.sensor_file);
  rig.tactile.frame_rate_hz = 1.0 / e.latency.tactile_frame_period;
  rig.control_rate_hz = 1.0 / e.latency.ur_cycle;
  rig.gripper.latency = e.latency.gripper_latency;
  rig.gripper.max_speed = e.latency.closing_speed;
  rig.gripper.min_speed = std::min(rig.gripper.min_speed, rig.gripper.max_speed);
  c.robot.tick_rate_hz = e.control_rate_hz;
  c.robot.duration = e.duration;
  // the controller, with the task offered
  c.controller = scene.controller->name;
  // parameters that name files (`model`, `*_file`) resolve like the scene's other paths
  std::map<std::string, std::string> params = scene.controller->params;
  for (auto& [key, value] : params) {
    const bool is_file = key == "model" || (key.size() > 5 && key.compare(key.size() - 5, 5, "_file") == 0);
    if (const auto resolved = is_file ? ResolveScenePath(value, scene.file) : std::nullopt) value = *resolved;
  }
  c.params = ControllerParams(params, scene.file);
  c.params.Offer("target_deg", Text(e.target * 180.0 / M_PI));
  c.params.Offer("slope_deg", Text(e.slope * 180.0 / M_PI));
  c.params.Offer("rate_hz", Text(e.control_rate_hz));
  const std::string id = e.bundled ? std::filesystem::path(e.object_urdf).stem().string() : std::string();
  const std::optional<int> opening = e.open_units ? e.open_units : BundledOpeningUnits(id);
  // a calibrated opening the controller will use holds for the calibration's step only
  if (opening && !e.open_units && !params.count("open_units"))
    if (const auto mismatch = CalibratedStepMismatch(scene.world.dt))
      throw ConfigError(scene.file + ": " + *mismatch +
                        ": give experiment.grasp.open_units for this step (e.g. --set experiment.grasp.open_units=N)");
  if (opening) c.params.Offer("open_units", std::to_string(*opening));
  // the lookahead l as calibrated for this simulator, for the controllers that close the gripper when the
  // DPM's v[l] reaches the target: the time from that decision to a stopped object is the gripper's,
  // whatever turns the object (gravity or the swing). The dpm_stopper's own default is the paper's l = 19.
  if (c.controller == "dpm_stopper" || c.controller == "centrifugal_whip")
    c.params.Offer("lookahead", std::to_string(ActiveCalibration().lookahead));
  c.target = e.target;
  for (const SceneEvent& ev : scene.events) c.events.push_back({ev.time, ev.target, ev.params});
  c.faults = scene.faults;
  return c;
}

}  // namespace slip

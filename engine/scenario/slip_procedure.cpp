#include "engine/scenario/slip_procedure.h"

#include <algorithm>
#include <cmath>

#include "controllers/common/free_slip_controller.h"
#include "engine/scenario/episode.h"
#include "engine/sim/sim_robot.h"
#include "engine/tactile/tactile_settings_loader.h"

namespace slip {
namespace {

constexpr double kProcedureBudget = 6.0;  // [s] episode time allowed before the slope (grasp and
                                          // validation time out after 2 s each)

}  // namespace

SlipResult RunSlip(const SlipRigConfig& rig_config, const SlipProcedureConfig& p,
                   const std::function<void(double)>& progress) {
  SimRobotConfig robot_config;
  robot_config.rig = rig_config;
  robot_config.duration = kProcedureBudget + p.seconds;
  if (p.baseline_frames > 0) robot_config.baseline_frames = p.baseline_frames;
  SimRobot robot(robot_config);
  FreeSlipConfig free;
  free.grasp.open_units = p.grip_force ? 0 : p.opening_units;  // force hold: keep the grasp, then hold F
  free.grasp.slope = p.slope;
  free.grasp.settle = p.settle;
  free.grasp.validation_frames = p.validation_frames;
  FreeSlipController controller(free);
  Episode episode(robot, controller);
  SlipResult r;
  auto fail = [&] {
    r.failed = true;
    r.failure = std::string(ControllerPhaseName(controller.Telemetry().phase)) + ": " + episode.failure();
    return r;
  };
  const bool running = episode.Start();
  r.pivot = robot.rig().pivot();
  r.baseline = episode.observation().tactile_baseline;
  if (!running) return episode.failed() ? fail() : r;

  // angles from the slope on: relative to the gripper in its slip pose (after the initial slope),
  // 0 = upright, as the paper's accelerometer read them: a sticking object starts at the slope
  const GraspProcedure& procedure = controller.procedure();
  bool forced = false, sloped = false;
  double start_angle = 0.0, t0 = 0.0;
  double previous_angle = robot.rig().truth().angle;  // truth when the controller last decided
  std::array<double, 2> previous_force = robot.rig().truth().normal_force;
  // stall check: the angle at the start of the current window; the first window starts once the
  // wrist has turned the slope (plus two UR cycles)
  const double slope_time = std::abs(p.slope) / robot.rig().description().tool_rotation_rate + 0.02;
  double window_start_time = slope_time, window_start_angle = 0.0;
  bool window_open = false;
  for (;;) {
    const bool more = episode.Tick();
    if (episode.failed()) return fail();
    const Observation& obs = episode.observation();
    const SlipRigTruth& truth = robot.rig().truth();
    if (p.grip_force && !forced && procedure.phase() == GraspPhase::kOpen) {
      // the simulator's force hold replaces the opening (pending register writes are dropped)
      robot.rig().CommandGripperForce(*p.grip_force);
      forced = true;
    }
    if (procedure.phase() == GraspPhase::kAborted) break;  // not validated: no slope
    if (!sloped && procedure.slope_time() >= 0.0) {
      // the slope was commanded on the previous observation
      sloped = true;
      r.validated = true;
      r.force_at_slope = previous_force;
      t0 = procedure.slope_time();
      start_angle = previous_angle - p.slope;
    }
    previous_angle = truth.angle;
    previous_force = truth.normal_force;
    if (sloped) {
      const double angle = truth.angle - start_angle;  // [rad]
      const double t = obs.time - t0;
      r.max_angle = std::max(r.max_angle, angle);
      if (r.time_to_90 < 0.0 && angle >= M_PI / 2) r.time_to_90 = t;
      if (r.time_to_180 < 0.0 && angle >= M_PI) r.time_to_180 = t;
      if (obs.tactile_fresh) {
        SlipSample s;
        s.time = t;
        s.angle = angle;
        s.label_angle = truth.label_angle - start_angle;
        s.normal_force = truth.normal_force;
        s.slip_distance = truth.slip_distance;
        s.frame = obs.tactile;
        r.samples.push_back(s);
      }
      if (progress && episode.ticks() % 10 == 0) progress(std::min(1.0, t / p.seconds));
      if (t + 1e-9 >= p.seconds) break;
      // the first recorded frame past 180 deg ends the run (the recording shows the whole turn)
      if (p.stop_past_180 && !r.samples.empty() && r.samples.back().angle >= M_PI) break;
      if (p.stall_seconds > 0.0 && t >= window_start_time) {
        if (window_open && angle - window_start_angle < p.stall_angle) {
          r.stalled = true;
          break;
        }
        window_open = true;
        window_start_angle = angle;
        window_start_time = t + p.stall_seconds;
      }
    }
    if (!more) break;
  }
  r.grasp_position = procedure.grasp_position();
  if (!p.grip_force) r.commanded_position = procedure.open_position();
  return r;
}

SlipRigConfig SlipRigFromScene(const SceneConfig& scene) {
  SlipRigConfig rig;
  rig.world = scene.world;
  rig.seed = scene.seed;
  rig.object_urdf = scene.slip ? scene.slip->object_urdf : std::string();
  if (scene.slip && !scene.slip->sensor_file.empty()) rig.tactile = LoadTactileSettings(scene.slip->sensor_file);
  return rig;
}

SlipProcedureConfig SlipProcedureFromScene(const SceneConfig& scene) {
  SlipProcedureConfig p;
  if (!scene.slip) return p;
  p.opening_units = scene.slip->opening_units.value_or(0);
  p.grip_force = scene.slip->grip_force;
  p.slope = scene.slip->slope;
  p.seconds = scene.slip->seconds;
  return p;
}

GridSearchResult GridSearchOpening(const SlipRigConfig& rig, int max_units, double seconds,
                                   const std::function<void(int)>& progress) {
  GridSearchResult g;
  for (int n = 0; n <= max_units; ++n) {
    if (progress) progress(n);
    SlipProcedureConfig p;
    p.opening_units = n;
    p.seconds = seconds;
    const SlipResult r = RunSlip(rig, p);
    g.max_angle_per_unit.push_back(r.max_angle);
    if (!r.failed && r.max_angle > M_PI / 2) {
      g.opening_units = n;
      g.time_to_90 = r.time_to_90;
      g.time_to_180 = r.time_to_180;
      break;
    }
  }
  return g;
}

}  // namespace slip

#include "engine/scenario/slip_procedure.h"

#include <algorithm>
#include <cmath>

#include "engine/sim/tool_rotation_drive.h"
#include "engine/tactile/tactile_settings_loader.h"

namespace slip {
namespace {

// runs the rig for `seconds`, stopping early on failure; true if it stayed healthy
bool RunFor(SlipRig& rig, double seconds) {
  const int steps = static_cast<int>(std::llround(seconds / rig.config().world.dt));
  for (int i = 0; i < steps; ++i)
    if (rig.Step() == StepStatus::kFailed) return false;
  return true;
}

// both pads see more than `threshold` counts above their baselines (contact, no ground truth)
bool BothPadsTouch(const SlipRig& rig) {
  const TactileSensor& t = rig.tactile();
  const double threshold = 20.0 * t.settings().counts.noise_sigma + 1.0;
  for (int p = 0; p < kTactilePads; ++p) {
    double above = 0.0;
    for (int i = 0; i < kTaxelsPerPad; ++i) {
      const int k = p * kTaxelsPerPad + i;
      above += std::max(0.0, t.frame().s[k] - t.baselines()[k]);
    }
    if (above < threshold) return false;
  }
  return true;
}

}  // namespace

SlipResult RunSlip(const SlipRigConfig& rig_config, const SlipProcedureConfig& p,
                   const std::function<void(double)>& progress) {
  SlipRig rig(rig_config);
  SlipResult r;
  r.pivot = rig.pivot();
  auto fail = [&](const char* phase) {
    r.failed = true;
    r.failure = std::string(phase) + ": " + rig.world().failure();
    return r;
  };

  // 0. the baseline a user captures before the grasp: the pads touch the object without load
  rig.HoldObject(true);
  if (p.baseline_frames > 0) {
    std::array<double, kFrameTaxels> sum{};
    for (int n = 0; n < p.baseline_frames;) {
      if (rig.Step() == StepStatus::kFailed) return fail("baseline");
      if (!rig.tactile().FrameReady()) continue;
      for (int i = 0; i < kFrameTaxels; ++i) sum[i] += rig.tactile().frame().s[i];
      r.baseline.time = rig.tactile().frame().time;
      ++n;
    }
    for (int i = 0; i < kFrameTaxels; ++i)
      r.baseline.s[i] = static_cast<uint16_t>(std::lround(sum[i] / p.baseline_frames));
  }

  // 1. full grasp with full force while the object is held, then let go
  if (p.grip_force) {
    rig.CommandGripperForce(*p.grip_force);
  } else {
    rig.CommandGripper(255, 255, 255);
  }
  if (!RunFor(rig, p.settle)) return fail("grasp");
  rig.HoldObject(false);
  if (!RunFor(rig, p.settle)) return fail("release");
  r.grasp_position = rig.gripper_status().g_po;

  // 2. open by n units from where the fingers stopped
  if (!p.grip_force) {
    const int target = std::clamp(static_cast<int>(r.grasp_position) - p.opening_units, 0, 255);
    r.commanded_position = static_cast<uint8_t>(target);
    rig.CommandGripper(r.commanded_position, 0, 255);
    if (!RunFor(rig, p.settle)) return fail("open");
  }

  // 3. validate: both pads feel the object for a few consecutive frames
  int good = 0;
  for (int i = 0; i < 100 && good < p.validation_frames; ++i) {
    if (rig.Step() == StepStatus::kFailed) return fail("validate");
    if (rig.tactile().FrameReady()) good = BothPadsTouch(rig) ? good + 1 : 0;
  }
  r.validated = good >= p.validation_frames;

  // 4. the initial slope, then free slip
  r.force_at_slope = rig.truth().normal_force;
  const double t0 = rig.time();
  // angles from here on: relative to the gripper in its slip pose (after the initial slope),
  // 0 = upright, as the paper's accelerometer read them: a sticking object starts at the slope
  const double start_angle = rig.truth().angle - p.slope;
  ToolRotationDrive drive(rig);
  drive.Command(p.slope);
  const int steps = static_cast<int>(std::llround(p.seconds / rig_config.world.dt));
  // stall check: the angle at the start of the current window; the first window starts once the
  // wrist has turned the slope (plus two UR cycles)
  const double slope_time = std::abs(p.slope) / rig.description().tool_rotation_rate + 0.02;
  double window_start_time = slope_time, window_start_angle = 0.0;
  bool window_open = false;
  for (int i = 0; i < steps; ++i) {
    if (drive.Step() == StepStatus::kFailed) return fail("slip");
    const SlipRigTruth& truth = rig.truth();
    const double angle = truth.angle - start_angle;  // [rad]
    r.max_angle = std::max(r.max_angle, angle);
    const double t = rig.time() - t0;
    if (r.time_to_90 < 0.0 && angle >= M_PI / 2) r.time_to_90 = t;
    if (r.time_to_180 < 0.0 && angle >= M_PI) r.time_to_180 = t;
    if (rig.tactile().FrameReady()) {
      SlipSample s;
      s.time = t;
      s.angle = angle;
      s.label_angle = truth.label_angle - start_angle;
      s.normal_force = truth.normal_force;
      s.slip_distance = truth.slip_distance;
      s.frame = rig.tactile().frame();
      r.samples.push_back(s);
    }
    if (progress && i % 100 == 0) progress(static_cast<double>(i) / steps);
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

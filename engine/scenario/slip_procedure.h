#pragma once
// The paper's free slip (README "The paper's numbers", the grasp procedure) on the simulated robot: an Episode of SimRobot and the free_slip controller
// (the grasp procedure: full grasp with full force, open by n units, validate, the initial slope
// of the wrist; then nothing stops the object), recorded from the rig's ground truth. And the grid
// search for the opening, made of such slips.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "engine/scenario/scene_config.h"
#include "engine/sim/slip_rig.h"

namespace slip {

struct SlipProcedureConfig {
  int opening_units = 0;                 // n: units opened after the full grasp (0..255)
  std::optional<double> grip_force;      // instead: hold this normal force per finger [N]
  double slope = 10.0 * M_PI / 180.0;    // initial slope of the wrist [rad]
  double seconds = 7.0;                  // free slip after the slope starts [s]
  bool stop_past_180 = false;            // end with the first frame past 180 deg (SlipSample::angle)
  double stall_seconds = 0.0;            // > 0: end once the object turned less than stall_angle in this
                                         // long, counted from the slope's end (it sticks) [s]
  double stall_angle = 0.5 * M_PI / 180.0;  // [rad] (the slowest creep that still turned 180 deg within
                                         // 8 s, Training A at its opening, is 1.2 deg/s)
  double settle = 0.3;                   // after the opening command, before validating [s]
  int validation_frames = 5;             // consecutive tactile frames with both pads in contact
  int baseline_frames = 0;               // open-gripper frames SimRobot averages into the baseline at
                                         // Connect; 0 = its default (0.05 s)
};

/// One tactile frame's worth of record (100 Hz).
struct SlipSample {
  double time = 0.0;                     // since the slope was commanded [s] (a control tick)
  double angle = 0.0;                    // true angle [rad], relative to the gripper's slip pose
                                         // (upright = world up after the slope; starts at the slope)
  double label_angle = 0.0;              // accelerometer label [rad]
  std::array<double, 2> normal_force{};  // [N]
  double slip_distance = 0.0;            // grasp point moved along the pads [m]
  TactileFrame frame;
};

struct SlipResult {
  std::vector<SlipSample> samples;
  double time_to_90 = -1.0;              // since the slope was commanded [s] (control ticks); -1 = never
  double time_to_180 = -1.0;             // [s]; -1 = never
  double max_angle = 0.0;                // [rad]
  uint8_t grasp_position = 0;            // gPO after the full grasp
  uint8_t commanded_position = 0;        // what "open n" wrote
  std::array<double, 2> force_at_slope{};  // pad forces when the slope started [N]
  bool validated = false;                // both pads felt the object before the slope (else the
                                         // procedure aborted: no slope, no samples)
  bool stalled = false;                  // ended early by stall_seconds
  TactileFrame baseline;                 // the open-gripper baseline the robot captured at Connect: the
                                         // rounded mean [counts] of those frames, d = 0
  bool failed = false;
  std::string failure;
  PivotQuantities pivot;
};

/// Runs the free slip through the control loop (the procedure's grasp, release and opening first;
/// `grip_force`: the opening is replaced by the simulator's force hold, which no real 2F-85 has).
/// `progress` (optional) gets the fraction done.
SlipResult RunSlip(const SlipRigConfig& rig, const SlipProcedureConfig& procedure,
                   const std::function<void(double)>& progress = {});

/// The rig and procedure a slip scene describes (scene seed and world settings included).
SlipRigConfig SlipRigFromScene(const SceneConfig& scene);
SlipProcedureConfig SlipProcedureFromScene(const SceneConfig& scene);

struct GridSearchResult {
  int opening_units = -1;                // smallest n in [0, max_units] slipping past 90 deg; -1 = none
  double time_to_90 = -1.0;              // at that opening [s]
  double time_to_180 = -1.0;
  std::vector<double> max_angle_per_unit;  // [rad], for n = 0..last tried
};

/// Opens one unit at a time after a full grasp; the smallest opening at which the object slips
/// more than 90 deg within `seconds` (the paper: 0..15 units, 7 s).
GridSearchResult GridSearchOpening(const SlipRigConfig& rig, int max_units = 15, double seconds = 7.0,
                                   const std::function<void(int)>& progress = {});

}  // namespace slip

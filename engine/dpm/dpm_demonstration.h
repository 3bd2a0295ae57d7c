#pragma once
// One recorded demonstration of a 180 deg slip, as the dataset file stores it (README "The paper's numbers", Data).

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/core/tactile_frame.h"

namespace slip {

struct DpmDemonstration {
  std::string object;                  // object id or URDF path
  int opening_units = 0;               // units opened after the full grasp
  uint64_t seed = 0;                   // the rig's seed (sensor noise, label model)
  double grasp_offset = 0.0;           // grasp point up the object's axis from its grasp frame [m]
  double object_tilt = 0.0;            // initial in-hand tilt [rad]
  double friction_scale = 1.0;         // object friction relative to nominal [-]
  double baseline_spread = 0.0;        // per-taxel baseline sigma of this sensor [counts]
  double time_to_180 = -1.0;           // since the slope started [s]; -1 = never reached
  // domain randomization's draws for this demo, SI units in the names (object_mass_kg, ...); empty
  // for a plain demo
  std::map<std::string, double> randomization;
  std::array<uint16_t, kFrameTaxels> baseline{};  // open-gripper baseline [counts]
  // per frame (100 Hz), index-aligned
  std::vector<std::array<uint16_t, kFrameTaxels>> static_frames;  // [counts] raw, baseline included
  std::vector<std::array<int16_t, kTactilePads>> dynamic_frames;  // [counts]
  std::vector<double> label_angle;     // accelerometer-model angle [rad] (the training target)
  std::vector<double> true_angle;      // simulator ground truth [rad]
  std::vector<double> time;            // since the slope started [s]

  int frames() const { return static_cast<int>(time.size()); }
  /// Frame i as the sensor published it (time, s, d).
  TactileFrame Frame(int i) const;
  TactileFrame BaselineFrame() const;
};

}  // namespace slip

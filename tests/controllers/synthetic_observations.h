#pragma once
// Synthetic observation streams for controller tests (no simulator): a 100 Hz clock, the gripper's
// registers as a 2F-85 would report a grasp, tactile frames pressing above a baseline with seeded
// noise, the tool turning to the slope, and an oracle angle that grows like a slip.

#include <cmath>
#include <random>
#include <vector>

#include "engine/core/observation.h"

namespace slip::testing {

struct SyntheticRun {
  double dt = 0.01;              // [s]
  double grasp_at = 0.1;         // [s] gOBJ reports the object from here
  double slip_rate = 1.0;        // [rad/s] the oracle angle grows like rate * (t - slip_from)^2 / 2 ...
  double slip_from = 1.2;        // [s]
  double pad_counts = 300.0;     // [counts] per taxel above baseline while grasped
  bool oracle = false;           // fill the oracle channel
  unsigned seed = 1;
};

inline std::vector<Observation> MakeObservations(const SyntheticRun& r, int ticks) {
  std::mt19937 rng(r.seed);
  std::normal_distribution<double> noise(0.0, 5.0);
  std::vector<Observation> out;
  for (int i = 0; i < ticks; ++i) {
    Observation o;
    o.time = i * r.dt;
    o.tactile_fresh = true;
    for (int k = 0; k < kFrameTaxels; ++k) o.tactile_baseline.s[k] = 1000;
    const bool grasped = o.time >= r.grasp_at;
    o.gripper.g_gto = 1;
    o.gripper.g_obj = grasped ? 2 : 0;
    o.gripper.g_po = grasped ? 200 : static_cast<std::uint8_t>(std::min(200.0, o.time / r.grasp_at * 200.0));
    for (int k = 0; k < kFrameTaxels; ++k)
      o.tactile.s[k] = static_cast<uint16_t>(1000.0 + (grasped ? r.pad_counts : 0.0) + noise(rng));
    o.tactile.d = {static_cast<int16_t>(noise(rng)), static_cast<int16_t>(noise(rng))};
    o.tactile.time = o.time;
    const double s = std::max(0.0, o.time - r.slip_from);
    o.tool_rotation = std::min(s, 0.1745);
    if (r.oracle) o.oracle.in_hand_angle = 0.5 * r.slip_rate * s * s;
    out.push_back(o);
  }
  return out;
}

}  // namespace slip::testing

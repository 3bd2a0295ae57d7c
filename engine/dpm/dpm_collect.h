#pragma once
// Collecting demonstrations on the slip rig (README "The paper's numbers", Data): each one grasps, opens by the
// object's grid-searched amount, gives the 10 deg initial slope and records at 100 Hz until the object
// has turned more than 180 deg. Seeded per-demo variation; parallel over demos, the result independent
// of the number of threads.

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/dpm/dpm_demonstration.h"

namespace slip {

struct DpmCollectConfig {
  int demos = 200;                          // demonstrations in all, objects taken in turn
  std::vector<std::string> objects{"train_a", "train_b"};
  uint64_t seed = 1;                        // demo i gets its own seed from (seed, i)
  int jobs = 0;                             // worker threads; 0 = all cores
  std::map<std::string, int> openings;      // per object: skip its grid search [units]
  // variation per demonstration (uniform in +-, a sensor's baseline spread fixed)
  // (the slip at the grid-searched opening is marginal by construction: +-1 mm, +-0.5 deg or +-1 %
  //  alone already spread Training B's time to 180 deg over 1.6..4.4 s, and stall some Training A demos)
  double grasp_offset_range = 0.001;        // grasp position along the object [m]
  double tilt_range = 0.5 * M_PI / 180.0;   // initial in-hand angle [rad]
  double friction_range = 0.01;             // relative friction [-]
  double baseline_spread = 15.0;            // per-taxel baseline sigma [counts]
  double max_seconds = 8.0;                 // give up on a demo that has not passed 180 deg by then [s]
  double stall_seconds = 1.0;               // or that turned under 0.5 deg in this long: it sticks [s]
  int baseline_frames = 10;                 // open-gripper frames averaged into the baseline
};

/// What collect reports as it goes: phase "gridsearch" or "demos", done and total in that phase.
using DpmCollectProgress = std::function<void(const std::string& phase, int done, int total)>;

struct DpmCollectResult {
  std::map<std::string, int> openings;      // per object [units] (grid-searched or given)
  std::vector<DpmDemonstration> demos;      // in demo order
  int skipped = 0;                          // demos that failed physically (left out, with a warning)
};

/// The grid-searched opening of each object (in parallel over objects and openings), then the demos.
/// Throws ConfigError for an unknown object or an object that never slips in 0..15 units.
DpmCollectResult CollectDemonstrations(const DpmCollectConfig& config, const DpmCollectProgress& progress = {});

/// The seed of demo `index` under collect seed `seed` (splitmix64 of both).
uint64_t DpmDemoSeed(uint64_t seed, int index);

}  // namespace slip

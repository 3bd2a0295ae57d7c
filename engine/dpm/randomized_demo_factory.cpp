#include "engine/dpm/randomized_demo_factory.h"

#include <algorithm>
#include <memory>

#include "engine/core/config_error.h"
#include "engine/dpm/draw_stream.h"
#include "engine/sim/sim_robot.h"

namespace slip {
namespace {

constexpr int kMaxOpening = 15;  // the grid search's range of openings [units]

}  // namespace

DpmDemoFactory RandomizedDemoFactory(const DpmCollectConfig& c, const DomainRandomization& spec,
                                     const std::vector<GeneratedObject>& pool, const std::map<std::string, int>& openings) {
  std::vector<GeneratedObject> usable;
  for (const GeneratedObject& o : pool)
    if (openings.count(o.urdf)) usable.push_back(o);
  if (usable.empty())
    throw ConfigError("collect: " + (spec.source.empty() ? std::string("randomization") : spec.source) +
                      ": no object of the pool has an opening (none slipped in the grid search?)");
  return [c, spec, usable, openings](int i) {
    const uint64_t seed = DpmDemoSeed(c.seed, i);
    DrawStream rng(seed);
    const GeneratedObject& object = usable[rng.Next() % usable.size()];
    const int grid = openings.at(object.urdf);
    SimRobotConfig robot;
    SlipRigConfig& rig = robot.rig;
    rig.object_urdf = object.urdf;
    rig.seed = seed;
    rig.grasp_offset = rng.In(spec.grasp_offset);
    rig.object_tilt = rng.In(spec.tilt);
    rig.friction_scale = rng.In(spec.demo_friction_scale);
    const int offset = rng.In(spec.opening_offset);
    rig.tactile.counts.baseline_spread = rng.In(spec.baseline_spread);
    rig.tactile.counts.noise_sigma = rng.In(spec.noise_sigma);
    DpmDemoSetup setup = SimFreeSlipDemo(c, robot, std::clamp(grid + offset, 0, kMaxOpening), object.urdf, seed);
    DpmDemonstration& info = setup.info;
    info.randomization = object.Draws();
    info.randomization["grid_opening_units"] = grid;
    info.randomization["opening_offset_units"] = offset;
    info.randomization["noise_sigma_counts"] = rig.tactile.counts.noise_sigma;
    return setup;
  };
}

}  // namespace slip

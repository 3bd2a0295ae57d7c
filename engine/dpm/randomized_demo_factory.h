#pragma once
// Collect on a domain-randomized pool: demonstration i's object and settings drawn from
// DpmDemoSeed(config.seed, i) alone (so a demo is the same whichever thread or process runs it).

#include <map>
#include <string>
#include <vector>

#include "engine/dpm/domain_randomization.h"
#include "engine/dpm/dpm_collect.h"
#include "engine/dpm/randomized_objects.h"

namespace slip {

/// The set-ups of a randomized collect. `openings` is keyed by the pool object's URDF path (the
/// object id the demos record, as collect records an object given as a file): its grid-searched
/// opening [units]. Demo i draws its object uniformly from the pool objects that have an opening
/// (those without, e.g. objects that never slipped, are left out), then its grasp offset, tilt,
/// friction scale, opening offset (the opening is the grid-searched one plus the offset, clamped to
/// 0..15), baseline spread and static noise sigma from `spec`'s demo ranges; the draws and the
/// object's own are stored in DpmDemonstration::randomization. The rig and recording settings not
/// drawn come from `config` (baseline frames, max_seconds, slope). Throws ConfigError when no pool
/// object has an opening.
DpmDemoFactory RandomizedDemoFactory(const DpmCollectConfig& config, const DomainRandomization& spec,
                                     const std::vector<GeneratedObject>& pool, const std::map<std::string, int>& openings);

}  // namespace slip

#pragma once
// A controlled experiment as a scene file describes it (experiment, controller, events blocks of
// scenes/README.md) turned into an ExperimentConfig, and the paper's grid-searched openings.

#include <optional>
#include <string>

#include "engine/scenario/experiment.h"
#include "engine/scenario/scene_config.h"

namespace slip {

/// The grid-searched opening [units] of a bundled object from the active calibration file
/// (engine/scenario/calibration.h; `slipsim gridsearch --object NAME` recomputes it), nullopt for
/// other names. Throws ConfigError when that file is missing or malformed.
std::optional<int> BundledOpeningUnits(const std::string& object_id);

/// The rig, robot, controller and events of a scene with an `experiment:` block (throws
/// ConfigError when it has none). The scene's target, opening and slope are offered to the
/// controller as target_deg, open_units and slope_deg (its own params override them); a
/// dpm_stopper is also offered the calibrated `lookahead`.
ExperimentConfig ExperimentConfigFromScene(const SceneConfig& scene);

}  // namespace slip

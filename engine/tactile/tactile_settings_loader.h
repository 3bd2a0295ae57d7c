#pragma once
// Tactile sensor files (YAML, format slipsim-tactile-1): taxel layout and model parameters.

#include <string>

#include "engine/tactile/tactile_settings.h"

namespace slip {

/// The Robotiq 4x7 fingertip file, relative to the repository root.
constexpr const char* kRobotiqTactileFile = "assets/sensors/robotiq_tactile_4x7.yaml";

/// Reads a sensor file. Required: `format: slipsim-tactile-1` and `layout` with `rows`, `cols` and
/// `pitch_mm: [x, y]` (or `centres_mm`: rows * cols [x, y] pairs, index = row * cols + col). Sections
/// `elastomer`, `static`, `dynamic`, `timing` and each of their keys are optional and default to
/// TactileSettings{} (the schema is commented in assets/sensors/robotiq_tactile_4x7.yaml). Keys with a
/// unit suffix are converted to SI. Throws ConfigError `file:line: key 'name': problem: hint` on a
/// missing file, malformed YAML, unknown or missing keys, wrong types and values out of range.
TactileSettings LoadTactileSettings(const std::string& file);

}  // namespace slip

#pragma once
// The command-line side of objects users bring: --material and --grasp-offset-mm on every
// command that takes an object URDF, and the note that says what was inferred for one.

#include <CLI/CLI.hpp>
#include <string>

namespace slip::cli {

/// Adds --material and --grasp-offset-mm to `cmd`; as they are parsed they become the process's
/// object defaults (engine/sim/object_defaults.h), used for every object URDF the command loads.
void AddObjectDefaultsOptions(CLI::App* cmd);

/// Loads an object URDF as the simulator will (throws ConfigError on bad input) and, when any
/// value was inferred rather than read from its sidecar, prints one note line on stderr.
void NoteInferredObject(const std::string& urdf);

}  // namespace slip::cli

#pragma once
// The controllers that ship with slipsim, registered by name (one line each in the .cpp).

#include "engine/core/controller_registry.h"

namespace slip {

/// Adds every built-in controller to `registry`.
void RegisterBuiltinControllers(ControllerRegistry& registry);

/// A registry holding the built-in controllers (built once, thread-safe).
const ControllerRegistry& BuiltinControllers();

}  // namespace slip

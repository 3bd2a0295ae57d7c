#pragma once
// A core header that reaches the simulator through another header.
#include <vector>
#include "engine/core/indirect.h"

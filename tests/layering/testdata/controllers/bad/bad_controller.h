#pragma once
// A controller that breaks the layering (input of include_layering_test.sh's own test).
#include "engine/core/fine.h"
#include "engine/dpm/learning_only.h"
#include <torch/torch.h>

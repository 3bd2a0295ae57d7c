#pragma once
// A 4x7 taxel heat map of one pad (ImGui draw list): counts above the open-gripper baseline.

#include "engine/core/tactile_frame.h"

namespace slip::viewer {

/// Draws pad `pad` (0 or 1) at the cursor, `cell` px per taxel; `full_scale` [counts] maps to white.
void TactileHeatmap(const TactileFrame& frame, const TactileFrame& baseline, int pad, float cell, float full_scale);

}  // namespace slip::viewer

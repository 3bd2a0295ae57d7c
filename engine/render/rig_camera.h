#pragma once
// Camera framings of the paper's rig, so that renders and the viewer start where the slip shows.

#include <string>
#include <vector>

#include "engine/render/camera.h"
#include "engine/sim/slip_rig.h"

namespace slip {

/// Framings: "grasp" (default: close up, looking nearly along the grasp axis, so the object's
/// turn in the fingers is a turn in the image, as in the paper's Fig. 1), "side" (across the
/// grasp axis), "overview" (the arm, gripper and object). Throws ConfigError for another name.
OrbitCamera RigCamera(const SlipRig& rig, const std::string& framing = "grasp");
std::vector<std::string> RigCameraFramings();

}  // namespace slip

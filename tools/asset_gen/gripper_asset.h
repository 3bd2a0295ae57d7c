#pragma once
// assets/robots/robotiq_2f85_tactile: a 2F-85-like parallel gripper with two prismatic fingers,
// tactile pads and their sensor frames pad_0 / pad_1.

#include "tools/asset_gen/asset_files.h"
#include "tools/asset_gen/urdf_writer.h"

namespace slip::asset_gen {

/// Adds the URDF, its contact sidecar and meshes/visual/*.obj; returns the robot as written.
UrdfRobot AddGripperAsset(AssetFiles& files);

}  // namespace slip::asset_gen

#pragma once
// assets/robots/ur5: the UR5 (CB3) URDF in the classic ros-industrial link frames, with
// generated visual meshes and cylinder collisions.

#include "tools/asset_gen/asset_files.h"
#include "tools/asset_gen/urdf_writer.h"

namespace slip::asset_gen {

/// Adds robots/ur5/ur5.urdf and robots/ur5/meshes/visual/*.obj; returns the robot as written.
UrdfRobot AddUr5Asset(AssetFiles& files);

}  // namespace slip::asset_gen

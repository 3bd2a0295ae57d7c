#pragma once
// assets/objects/<id>: the eight graspable objects of the paper's Table I as lathe solids, each with
// its COM at the link origin, a `grasp` frame and a contact sidecar.

#include <string>
#include <vector>

#include "tools/asset_gen/asset_files.h"

namespace slip::asset_gen {

/// What was generated for one object (for the summary and the tests).
struct ObjectSummary {
  std::string id;
  std::string shape;
  double mass = 0.0;            // [kg]
  double surface_radius = 0.0;  // at the grasp [m]
  double length = 0.0;          // along the long axis [m]
  double com_distance = 0.0;    // COM to grasp axis [m]
  double volume = 0.0;          // [m^3]
  double density = 0.0;         // [kg/m^3]
};

/// Adds objects/<id>/<id>.urdf, <id>.contact.yaml and meshes/<id>_visual.obj,
/// meshes/<id>_collision.stl for every object; returns one summary per object.
std::vector<ObjectSummary> AddObjectAssets(AssetFiles& files);

}  // namespace slip::asset_gen

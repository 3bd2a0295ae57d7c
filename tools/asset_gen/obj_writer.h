#pragma once
// Wavefront OBJ text of a shaded mesh: positions "%.6f" [m], normals "%.4f", 1-based faces.

#include <string>

#include "tools/asset_gen/shaded_mesh.h"

namespace slip::asset_gen {

/// The whole file as text; `name` becomes the object name and goes into the header comment.
/// Same mesh -> same bytes.
std::string WriteObj(const ShadedMesh& mesh, const std::string& name);

}  // namespace slip::asset_gen

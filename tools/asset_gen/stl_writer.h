#pragma once
// Binary STL bytes of a triangle mesh (little-endian float32, facet normals from the vertices).

#include <string>

#include "engine/core/triangle_mesh.h"

namespace slip::asset_gen {

/// The whole file as bytes; the 80-byte header carries `name`. Same mesh -> same bytes.
std::string WriteBinaryStl(const TriangleMesh& mesh, const std::string& name);

}  // namespace slip::asset_gen

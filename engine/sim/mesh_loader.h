#pragma once
// Triangle meshes from STL, OBJ and COLLADA (DAE) files, read with assimp.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/triangle_mesh.h"

namespace slip {

/// A triangle mesh in the file's own frame, already multiplied by the URDF scale.
struct MeshData {
  std::string file;                                   // absolute path it came from
  TriangleMesh mesh;                                  // [m], scaled; every vertex is used
  std::vector<Eigen::Vector3d> normals;               // per vertex, unit, outward (may be empty)
  Eigen::Vector3d aabb_min = Eigen::Vector3d::Zero(); // [m], of mesh.vertices
  Eigen::Vector3d aabb_max = Eigen::Vector3d::Zero(); // [m], of mesh.vertices
};

/// Loads every mesh in the file (all nodes' transforms applied), merged into one, scaled.
///
/// - Formats by extension, any letter case: .stl (ASCII or binary), .obj, .dae.
/// - Units: STL and OBJ coordinates are taken as metres. COLLADA's <unit meter="..."> is applied,
///   so a millimetre file comes out in metres; its <up_axis> is not (URDF meshes are in the
///   link's frame as written, as DART and RViz read them), so coordinates keep the file's own axes.
/// - Polygons are triangulated; points, lines and zero-area triangles are dropped; vertices that
///   are identical (position and normal) are welded, so a flat-shaded box has 24 vertices.
/// - `scale` [-] multiplies each axis. A negative component mirrors: the triangles' winding is
///   flipped back so that it stays counter-clockwise seen from outside, and normals stay outward.
/// - Normals: the file's, else flat ones per face; each transformed with the inverse transpose
///   and normalised. A zero normal in the file becomes the mean of the vertex's triangle normals.
/// - Deterministic: the same file and scale give identical output. Prints nothing.
///
/// Throws ConfigError, whose message starts with `file: ` and is one of
///   `invalid mesh scale (x, y, z): every component must be finite and non-zero`
///   `mesh file not found: ...`, `mesh path is not a regular file: ...`,
///   `mesh file has no extension: ...`, `unsupported mesh format '.ext': ...`,
///   `cannot read mesh: <assimp's reason>: check the file is STL, OBJ or DAE`,
///   `mesh has no triangles: ...`, `mesh has a non-finite vertex coordinate: ...`.
MeshData LoadMesh(const std::string& file, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace slip

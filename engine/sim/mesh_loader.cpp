#include "engine/sim/mesh_loader.h"

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <locale>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "engine/core/config_error.h"

namespace slip {
namespace {

// triangulate polygons, drop points and lines, add flat normals where the file has none, weld
// identical vertices; keep only positions and normals so that texture coordinates and colours do
// not keep vertices apart. (aiProcess_FindDegenerates is not used: its area test has an absolute
// threshold that removes real triangles of small parts; AppendMesh drops collapsed ones instead.)
constexpr unsigned int kPostProcess = aiProcess_ValidateDataStructure | aiProcess_RemoveComponent |
                                      aiProcess_Triangulate | aiProcess_SortByPType |
                                      aiProcess_GenNormals | aiProcess_JoinIdenticalVertices;

constexpr int kRemovedComponents =
    aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS | aiComponent_TEXCOORDS |
    aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS | aiComponent_TEXTURES | aiComponent_LIGHTS |
    aiComponent_CAMERAS | aiComponent_MATERIALS;

const char* const kFormatHint = "check the file is STL, OBJ or DAE";
const char* const kNoTrianglesHint = "export the mesh with faces (points and lines are ignored)";

[[noreturn]] void Fail(const std::string& file, const std::string& problem,
                       const std::string& hint) {
  ThrowConfigError(ErrorSite{file, 0, "", ""}, problem, hint);
}

std::string FormatVector(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

std::string LowerAscii(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

// assimp's message as one line, without the final full stop (the hint follows it)
std::string OneLine(const char* text) {
  std::string s = text != nullptr ? text : "";
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '.')) s.pop_back();
  return s.empty() ? std::string("unknown assimp error") : s;
}

bool HasPolygon(const aiScene& scene) {
  for (unsigned int m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (mesh == nullptr || mesh->mFaces == nullptr) continue;
    for (unsigned int f = 0; f < mesh->mNumFaces; ++f) {
      if (mesh->mFaces[f].mNumIndices >= 3) return true;
    }
  }
  return false;
}

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int c = 0; c < 4; ++c) {
      out(r, c) = static_cast<double>(m[r][c]);
    }
  }
  return out;
}

// cofactor matrix det(A) A^-T, defined for singular A too
Eigen::Matrix3d Cofactor(const Eigen::Matrix3d& a) {
  Eigen::Matrix3d cof;
  cof.col(0) = a.col(1).cross(a.col(2));
  cof.col(1) = a.col(2).cross(a.col(0));
  cof.col(2) = a.col(0).cross(a.col(1));
  return cof;
}

// a normal that cannot be normalized is marked by a zero vector
Eigen::Vector3d UnitOrZero(const Eigen::Vector3d& n) {
  const double length = n.norm();
  if (!std::isfinite(length) || !(length > 0.0)) return Eigen::Vector3d::Zero();
  return n / length;
}

// appends one instance of an assimp mesh, placed by X (the scale already folded in); only the
// vertices that its kept triangles use are copied
void AppendMesh(const std::string& file, const aiMesh& in, const Eigen::Matrix4d& X,
                MeshData& out) {
  if ((in.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0 || in.mFaces == nullptr) return;
  if (out.mesh.vertices.size() + in.mNumVertices >
      static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    Fail(file, "mesh has too many vertices", "simplify the mesh");
  }

  const Eigen::Matrix3d A = X.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = X.topRightCorner<3, 1>();
  const double det = A.determinant();
  // normals go with the inverse transpose; sign(det) keeps a mirror's normals pointing outward
  const Eigen::Matrix3d N = (det < 0.0 ? -1.0 : 1.0) * Cofactor(A);
  const bool mirrored = det < 0.0;

  const auto position = [&](unsigned int i) -> Eigen::Vector3d {
    if (i >= in.mNumVertices) Fail(file, "cannot read mesh: face index out of range", kFormatHint);
    const aiVector3D& p = in.mVertices[i];
    const Eigen::Vector3d v =
        A * Eigen::Vector3d(static_cast<double>(p.x), static_cast<double>(p.y),
                            static_cast<double>(p.z)) +
        t;
    if (!v.allFinite()) {
      Fail(file, "mesh has a non-finite vertex coordinate", "repair or re-export the mesh");
    }
    return v;
  };
  std::vector<int> merged(in.mNumVertices, -1);  // index in out, -1 = not copied yet
  const auto use = [&](unsigned int i, const Eigen::Vector3d& v) -> int {
    if (merged[i] >= 0) return merged[i];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    if (in.mNormals != nullptr) {
      const aiVector3D& m = in.mNormals[i];
      n = UnitOrZero(N * Eigen::Vector3d(static_cast<double>(m.x), static_cast<double>(m.y),
                                         static_cast<double>(m.z)));
    }
    merged[i] = static_cast<int>(out.mesh.vertices.size());
    out.mesh.vertices.push_back(v);
    out.normals.push_back(n);
    return merged[i];
  };

  // triangles in file order, without those of zero area (collapsed or collinear corners: no
  // normal, useless to a collision shape); a mirror gets its winding flipped back to
  // counter-clockwise seen from outside
  for (unsigned int f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3 || face.mIndices == nullptr) continue;
    const unsigned int i0 = face.mIndices[0];
    const unsigned int i1 = face.mIndices[1];
    const unsigned int i2 = face.mIndices[2];
    const Eigen::Vector3d p0 = position(i0);
    const Eigen::Vector3d p1 = position(i1);
    const Eigen::Vector3d p2 = position(i2);
    if ((p1 - p0).cross(p2 - p0).isZero(0.0)) continue;
    const int a = use(i0, p0);
    const int b = use(i1, p1);
    const int c = use(i2, p2);
    if (mirrored) {
      out.mesh.triangles.emplace_back(a, c, b);
    } else {
      out.mesh.triangles.emplace_back(a, b, c);
    }
  }
}

// normals that the file gave as zero (or that did not survive the transform) become the
// area-weighted mean of the vertex's triangle normals; where those cancel (two faces of a sheet),
// the normal of the vertex's first triangle. Every vertex has one: AppendMesh copies only
// vertices of kept triangles, which have non-zero area.
void RepairNormals(MeshData& out) {
  bool any_missing = false;
  for (const Eigen::Vector3d& n : out.normals) any_missing = any_missing || n.isZero(0.0);
  if (!any_missing) return;
  const auto& v = out.mesh.vertices;
  std::vector<Eigen::Vector3d> sum(v.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> first(v.size(), Eigen::Vector3d::Zero());
  for (const Eigen::Vector3i& tri : out.mesh.triangles) {
    const Eigen::Vector3d area2 = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]);
    for (int k = 0; k < 3; ++k) {
      sum[tri[k]] += area2;
      if (first[tri[k]].isZero(0.0)) first[tri[k]] = UnitOrZero(area2);
    }
  }
  for (std::size_t i = 0; i < out.normals.size(); ++i) {
    if (!out.normals[i].isZero(0.0)) continue;
    out.normals[i] = UnitOrZero(sum[i]);
    if (out.normals[i].isZero(0.0)) out.normals[i] = first[i];
  }
}

}  // namespace

MeshData LoadMesh(const std::string& file, const Eigen::Vector3d& scale) {
  // arguments and the file itself, before assimp sees it
  if (!scale.allFinite() || (scale.array() == 0.0).any()) {
    Fail(file, "invalid mesh scale " + FormatVector(scale),
         "every component must be finite and non-zero");
  }
  const std::filesystem::path path(file);
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    Fail(file, "mesh file not found", "check the path and the file name");
  }
  if (!std::filesystem::is_regular_file(status)) {
    Fail(file, "mesh path is not a regular file", "give the path of an STL, OBJ or DAE file");
  }
  const std::string extension = LowerAscii(path.extension().string());
  if (extension.empty()) {
    Fail(file, "mesh file has no extension", "name it .stl, .obj or .dae");
  }
  if (extension != ".stl" && extension != ".obj" && extension != ".dae") {
    Fail(file, "unsupported mesh format '" + path.extension().string() + "'",
         "use STL, OBJ or DAE (COLLADA)");
  }

  // read; no DefaultLogger is created, so assimp prints nothing.
  // COLLADA: the <unit> scale stays in the root transform (lengths come out in metres) but the
  // up_axis rotation is not applied, so coordinates keep the file's own axes as URDF expects
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, kRemovedComponents);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(file, 0);
  if (scene == nullptr) {
    Fail(file, "cannot read mesh: " + OneLine(importer.GetErrorString()), kFormatHint);
  }
  // no polygon at all: say so, rather than pass on the post-processing's complaint about it
  if (!HasPolygon(*scene)) {
    Fail(file, "mesh has no triangles", kNoTrianglesHint);
  }
  scene = importer.ApplyPostProcessing(kPostProcess);
  if (scene == nullptr) {
    Fail(file, "cannot read mesh: " + OneLine(importer.GetErrorString()), kFormatHint);
  }

  MeshData out;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  out.file = ec ? file : absolute.lexically_normal().string();

  // walk the node tree depth first, in file order, composing each node's transform
  if (scene->mRootNode != nullptr) {
    const Eigen::Matrix4d S = Eigen::Vector4d(scale.x(), scale.y(), scale.z(), 1.0).asDiagonal();
    std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack;
    stack.emplace_back(scene->mRootNode, S * ToEigen(scene->mRootNode->mTransformation));
    while (!stack.empty()) {
      const aiNode* node = stack.back().first;
      const Eigen::Matrix4d X = stack.back().second;
      stack.pop_back();
      for (unsigned int i = 0; i < node->mNumMeshes; ++i) {
        const unsigned int index = node->mMeshes[i];
        if (index < scene->mNumMeshes && scene->mMeshes[index] != nullptr) {
          AppendMesh(file, *scene->mMeshes[index], X, out);
        }
      }
      for (unsigned int i = node->mNumChildren; i > 0; --i) {
        const aiNode* child = node->mChildren[i - 1];
        if (child != nullptr) stack.emplace_back(child, X * ToEigen(child->mTransformation));
      }
    }
  }
  if (out.mesh.triangles.empty()) {
    Fail(file, "mesh has no triangles", kNoTrianglesHint);
  }
  RepairNormals(out);

  // bounding box
  out.aabb_min = out.mesh.vertices.front();
  out.aabb_max = out.mesh.vertices.front();
  for (const Eigen::Vector3d& v : out.mesh.vertices) {
    out.aabb_min = out.aabb_min.cwiseMin(v);
    out.aabb_max = out.aabb_max.cwiseMax(v);
  }
  return out;
}

}  // namespace slip

#include "engine/sim/mesh_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/core/config_error.h"
#include "slip_build_info.h"

namespace slip {
namespace {

// test meshes are written as float: positions agree to ~1e-8 m
constexpr double kTol = 1e-7;

std::string MeshPath(const std::string& name) {
  return std::string(SLIP_SOURCE_DIR) + "/tests/testdata/meshes/" + name;
}

// what() of the ConfigError LoadMesh throws, "" when it loads
std::string LoadError(const std::string& file,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
  try {
    LoadMesh(file, scale);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

Eigen::Vector3d FaceNormal(const MeshData& m, const Eigen::Vector3i& tri) {
  const auto& v = m.mesh.vertices;
  return (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]).normalized();
}

// indices in range, every vertex used, no zero-area triangle, unit normals, aabb = vertex bounds;
// with flat = true each corner's normal is its triangle's (winding) normal
void ExpectWellFormed(const MeshData& m, bool flat = true) {
  const auto& v = m.mesh.vertices;
  ASSERT_FALSE(v.empty());
  ASSERT_EQ(m.normals.size(), v.size());
  std::vector<bool> used(v.size(), false);
  for (const Eigen::Vector3i& tri : m.mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(tri[k], 0);
      ASSERT_LT(tri[k], static_cast<int>(v.size()));
      used[tri[k]] = true;
    }
    EXPECT_GT((v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]).norm(), 0.0);
    if (flat) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_GT(FaceNormal(m, tri).dot(m.normals[tri[k]]), 1.0 - 1e-6)
            << "corner " << k << " normal " << m.normals[tri[k]].transpose();
      }
    }
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_TRUE(used[i]) << "vertex " << i << " is in no triangle";
    EXPECT_NEAR(m.normals[i].norm(), 1.0, 1e-12) << "normal " << i;
  }
  Eigen::Vector3d lo = v.front();
  Eigen::Vector3d hi = v.front();
  for (const Eigen::Vector3d& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_EQ(m.aabb_min, lo);
  EXPECT_EQ(m.aabb_max, hi);
}

// for a convex mesh: windings and normals point away from the centroid
void ExpectOutward(const MeshData& m) {
  const auto& v = m.mesh.vertices;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : v) centroid += p;
  centroid /= static_cast<double>(v.size());
  for (const Eigen::Vector3i& tri : m.mesh.triangles) {
    const Eigen::Vector3d middle = (v[tri[0]] + v[tri[1]] + v[tri[2]]) / 3.0;
    EXPECT_GT(FaceNormal(m, tri).dot(middle - centroid), 0.0) << "triangle " << tri.transpose();
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_GT(m.normals[i].dot(v[i] - centroid), 0.0) << "normal " << i;
  }
}

void ExpectVectorNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                      double tol = kTol) {
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tol)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

TEST(MeshLoaderTest, StlTetrahedronLoads) {
  const MeshData m = LoadMesh(MeshPath("tetrahedron.stl"));
  EXPECT_EQ(m.file, MeshPath("tetrahedron.stl"));
  // four flat facets: each corner is three vertices, one per facet normal
  EXPECT_EQ(m.mesh.vertices.size(), 12u);
  EXPECT_EQ(m.mesh.triangles.size(), 4u);
  ExpectVectorNear(m.aabb_min, Eigen::Vector3d(0.0, 0.0, 0.0));
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.1, 0.2, 0.3));
  ExpectWellFormed(m);
  ExpectOutward(m);
  // the slanted facet's normal from the file, (6, 3, 2) / 7
  int slanted = 0;
  for (const Eigen::Vector3d& n : m.normals) {
    if (n.isApprox(Eigen::Vector3d(6.0, 3.0, 2.0) / 7.0, 1e-6)) ++slanted;
  }
  EXPECT_EQ(slanted, 3);
}

TEST(MeshLoaderTest, BinaryStlLoadsLikeAscii) {
  // its 80-byte header starts with "solid", as many CAD exporters write it
  const MeshData ascii = LoadMesh(MeshPath("tetrahedron.stl"));
  const MeshData binary = LoadMesh(MeshPath("tetrahedron_binary.stl"));
  EXPECT_EQ(binary.mesh.vertices, ascii.mesh.vertices);
  EXPECT_EQ(binary.mesh.triangles, ascii.mesh.triangles);
  ExpectWellFormed(binary);
  ExpectOutward(binary);
}

TEST(MeshLoaderTest, ExtensionLetterCaseIgnored) {
  const MeshData lower = LoadMesh(MeshPath("tetrahedron.stl"));
  const MeshData upper = LoadMesh(MeshPath("tetrahedron_upper_case.STL"));
  EXPECT_EQ(upper.mesh.vertices, lower.mesh.vertices);
  EXPECT_EQ(upper.mesh.triangles, lower.mesh.triangles);
}

TEST(MeshLoaderTest, ObjCubeLoadsTriangulatedWithFlatNormals) {
  const MeshData m = LoadMesh(MeshPath("cube.obj"));
  // six quads -> twelve triangles; generated flat normals -> four vertices per side
  EXPECT_EQ(m.mesh.vertices.size(), 24u);
  EXPECT_EQ(m.mesh.triangles.size(), 12u);
  ExpectVectorNear(m.aabb_min, Eigen::Vector3d(-0.05, -0.05, 0.0));
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.05, 0.05, 0.1));
  ExpectWellFormed(m);
  ExpectOutward(m);
}

// box_mm_z_up.dae: a 20 x 40 x 60 mm box in millimetres (<unit meter="0.001">), Z_UP, placed by a
// parent node (<matrix>, translation (100, 200, 300) mm) and again by its child (translate
// (0, 0, 100) mm, rotate 90 deg about z).
TEST(MeshLoaderTest, DaeNodeTransformsAndUnitApplied) {
  const MeshData m = LoadMesh(MeshPath("box_mm_z_up.dae"));
  EXPECT_EQ(m.mesh.vertices.size(), 48u);
  EXPECT_EQ(m.mesh.triangles.size(), 24u);
  // in metres, in the file's axes: assimp's Z_UP -> Y_UP rotation would swap y and z here
  ExpectVectorNear(m.aabb_min, Eigen::Vector3d(0.08, 0.18, 0.27));
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.12, 0.22, 0.43));
  ExpectWellFormed(m);

  // each instance on its own: the parent's box as modelled, the child's turned 90 deg about z
  Eigen::AlignedBox3d parent;
  Eigen::AlignedBox3d child;
  int parent_vertices = 0;
  for (const Eigen::Vector3d& p : m.mesh.vertices) {
    if (p.z() < 0.35) {
      parent.extend(p);
      ++parent_vertices;
    } else {
      child.extend(p);
    }
  }
  EXPECT_EQ(parent_vertices, 24);
  ExpectVectorNear(parent.min(), Eigen::Vector3d(0.09, 0.18, 0.27));
  ExpectVectorNear(parent.max(), Eigen::Vector3d(0.11, 0.22, 0.33));
  ExpectVectorNear(child.min(), Eigen::Vector3d(0.08, 0.19, 0.37));
  ExpectVectorNear(child.max(), Eigen::Vector3d(0.12, 0.21, 0.43));
}

TEST(MeshLoaderTest, ScaleMultipliesEachAxisAndNormalsFollow) {
  const Eigen::Vector3d scale(2.0, 3.0, 4.0);
  const MeshData plain = LoadMesh(MeshPath("tetrahedron.stl"));
  const MeshData m = LoadMesh(MeshPath("tetrahedron.stl"), scale);
  ASSERT_EQ(m.mesh.vertices.size(), plain.mesh.vertices.size());
  EXPECT_EQ(m.mesh.triangles, plain.mesh.triangles);
  for (std::size_t i = 0; i < m.mesh.vertices.size(); ++i) {
    ExpectVectorNear(m.mesh.vertices[i], plain.mesh.vertices[i].cwiseProduct(scale), 1e-15);
  }
  ExpectVectorNear(m.aabb_min, Eigen::Vector3d(0.0, 0.0, 0.0));
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.2, 0.6, 1.2));
  // the slanted facet through (0.2, 0, 0), (0, 0.6, 0), (0, 0, 1.2) has normal (6, 2, 1) / sqrt(41):
  // normals go with the inverse scale, not the scale
  int slanted = 0;
  for (const Eigen::Vector3d& n : m.normals) {
    if (n.isApprox(Eigen::Vector3d(6.0, 2.0, 1.0) / std::sqrt(41.0), 1e-6)) ++slanted;
  }
  EXPECT_EQ(slanted, 3);
  ExpectWellFormed(m);
  ExpectOutward(m);
}

TEST(MeshLoaderTest, NegativeScaleMirrorsAndStaysOutward) {
  const MeshData m = LoadMesh(MeshPath("tetrahedron.stl"), Eigen::Vector3d(-1.0, 1.0, 1.0));
  EXPECT_EQ(m.mesh.triangles.size(), 4u);
  ExpectVectorNear(m.aabb_min, Eigen::Vector3d(-0.1, 0.0, 0.0));
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.0, 0.2, 0.3));
  ExpectWellFormed(m);
  ExpectOutward(m);
}

TEST(MeshLoaderTest, SameFileGivesIdenticalOutput) {
  for (const char* name : {"box_mm_z_up.dae", "cube.obj", "tetrahedron.stl"}) {
    SCOPED_TRACE(name);
    const MeshData a = LoadMesh(MeshPath(name), Eigen::Vector3d(1.5, -0.5, 2.0));
    const MeshData b = LoadMesh(MeshPath(name), Eigen::Vector3d(1.5, -0.5, 2.0));
    EXPECT_EQ(a.file, b.file);
    EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
    EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.aabb_min, b.aabb_min);
    EXPECT_EQ(a.aabb_max, b.aabb_max);
  }
}

TEST(MeshLoaderTest, TextureSeamsDoNotSplitVertices) {
  // the diagonal's two corners carry different texture coordinates in each triangle
  const MeshData m = LoadMesh(MeshPath("uv_seam.obj"));
  EXPECT_EQ(m.mesh.triangles.size(), 2u);
  EXPECT_EQ(m.mesh.vertices.size(), 4u);
  ExpectWellFormed(m);
}

TEST(MeshLoaderTest, PointsAndLinesDropped) {
  const MeshData m = LoadMesh(MeshPath("mixed_primitives.obj"));
  EXPECT_EQ(m.mesh.triangles.size(), 1u);
  EXPECT_EQ(m.mesh.vertices.size(), 3u);
  ExpectVectorNear(m.aabb_min, Eigen::Vector3d(0.0, 0.0, 0.0));
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.1, 0.1, 0.0));
  ExpectWellFormed(m);
}

TEST(MeshLoaderTest, ZeroAreaTrianglesDropped) {
  // one real facet, one with two equal corners, one with collinear corners
  const MeshData m = LoadMesh(MeshPath("degenerate_facets.stl"));
  EXPECT_EQ(m.mesh.triangles.size(), 1u);
  EXPECT_EQ(m.mesh.vertices.size(), 3u);
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.1, 0.1, 0.0));
  ExpectWellFormed(m);
}

TEST(MeshLoaderTest, SmallTrianglesKept) {
  // 0.5 mm^2: below the absolute area threshold of assimp's FindDegenerates
  const MeshData m = LoadMesh(MeshPath("tiny_triangle.stl"));
  EXPECT_EQ(m.mesh.triangles.size(), 1u);
  ExpectVectorNear(m.aabb_max, Eigen::Vector3d(0.001, 0.001, 0.0), 1e-10);
  ExpectWellFormed(m);
}

TEST(MeshLoaderTest, ZeroNormalsInFileReplacedByFaceNormal) {
  const MeshData m = LoadMesh(MeshPath("zero_normals.obj"));
  ASSERT_EQ(m.normals.size(), 3u);
  for (const Eigen::Vector3d& n : m.normals) EXPECT_EQ(n, Eigen::Vector3d::UnitZ());
  ExpectWellFormed(m);
}

TEST(MeshLoaderTest, CancellingZeroNormalsTakeTheFirstTriangle) {
  // both faces of one sheet share the vertices: their normals sum to zero
  const MeshData m = LoadMesh(MeshPath("sheet_zero_normals.obj"));
  EXPECT_EQ(m.mesh.triangles.size(), 2u);
  ASSERT_EQ(m.normals.size(), 3u);
  for (const Eigen::Vector3d& n : m.normals) EXPECT_EQ(n, Eigen::Vector3d::UnitZ());
  ExpectWellFormed(m, /*flat=*/false);
}

TEST(MeshLoaderTest, PrintsNothing) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  LoadMesh(MeshPath("box_mm_z_up.dae"));
  LoadError(MeshPath("garbage.stl"));
  LoadError(MeshPath("truncated.dae"));
  LoadError(MeshPath("bad_index.obj"));
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

// errors: each on its exact message

TEST(MeshLoaderErrorTest, FileNotFound) {
  const std::string file = MeshPath("missing.stl");
  EXPECT_EQ(LoadError(file), file + ": mesh file not found: check the path and the file name");
}

TEST(MeshLoaderErrorTest, FolderInsteadOfFile) {
  const std::string folder = std::string(SLIP_SOURCE_DIR) + "/tests/testdata/meshes";
  EXPECT_EQ(LoadError(folder), folder + ": mesh path is not a regular file: give the path of an "
                                        "STL, OBJ or DAE file");
}

TEST(MeshLoaderErrorTest, NoExtension) {
  const std::string file = MeshPath("no_extension");  // an STL tetrahedron inside
  EXPECT_EQ(LoadError(file), file + ": mesh file has no extension: name it .stl, .obj or .dae");
}

TEST(MeshLoaderErrorTest, UnsupportedExtension) {
  const std::string file = MeshPath("cube.ply");  // a valid PLY that assimp itself could read
  EXPECT_EQ(LoadError(file),
            file + ": unsupported mesh format '.ply': use STL, OBJ or DAE (COLLADA)");
}

TEST(MeshLoaderErrorTest, EmptyFile) {
  const std::string file = MeshPath("empty.stl");
  EXPECT_EQ(LoadError(file),
            file + ": cannot read mesh: File is empty: check the file is STL, OBJ or DAE");
}

TEST(MeshLoaderErrorTest, GarbageBytes) {
  const std::string file = MeshPath("garbage.stl");
  EXPECT_EQ(LoadError(file), file + ": cannot read mesh: Failed to determine STL storage "
                                    "representation for " +
                                 file + ": check the file is STL, OBJ or DAE");
}

TEST(MeshLoaderErrorTest, TruncatedDae) {
  const std::string file = MeshPath("truncated.dae");
  EXPECT_EQ(LoadError(file), file + ": cannot read mesh: Unable to read file, malformed XML: "
                                    "check the file is STL, OBJ or DAE");
}

TEST(MeshLoaderErrorTest, ObjFaceIndexOutOfRange) {
  const std::string file = MeshPath("bad_index.obj");
  EXPECT_EQ(LoadError(file), file + ": cannot read mesh: OBJ: vertex index out of range: "
                                    "check the file is STL, OBJ or DAE");
}

TEST(MeshLoaderErrorTest, NoTriangles) {
  // vertices only; a polyline only; only a zero-area facet
  for (const char* name : {"no_faces.obj", "lines_only.obj", "all_degenerate.stl"}) {
    const std::string file = MeshPath(name);
    EXPECT_EQ(LoadError(file), file + ": mesh has no triangles: export the mesh with faces "
                                      "(points and lines are ignored)");
  }
}

TEST(MeshLoaderErrorTest, NonFiniteVertex) {
  for (const char* name : {"nan_vertex.stl", "inf_vertex.stl"}) {
    const std::string file = MeshPath(name);
    EXPECT_EQ(LoadError(file),
              file + ": mesh has a non-finite vertex coordinate: repair or re-export the mesh");
  }
}

TEST(MeshLoaderErrorTest, BadScale) {
  const std::string file = MeshPath("tetrahedron.stl");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string hint = ": every component must be finite and non-zero";
  EXPECT_EQ(LoadError(file, Eigen::Vector3d(1.0, 0.0, 2.5)),
            file + ": invalid mesh scale (1, 0, 2.5)" + hint);
  EXPECT_EQ(LoadError(file, Eigen::Vector3d(1.0, nan, 1.0)),
            file + ": invalid mesh scale (1, nan, 1)" + hint);
  EXPECT_EQ(LoadError(file, Eigen::Vector3d(-inf, 1.0, 1.0)),
            file + ": invalid mesh scale (-inf, 1, 1)" + hint);
}

}  // namespace
}  // namespace slip

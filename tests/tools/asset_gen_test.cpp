// Tests of tools/asset_gen: the committed assets are exactly what the generator makes, and the
// generated geometry, frames and numbers are those assets/README.md states.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/mesh_mass_properties.h"
#include "tools/asset_gen/asset_catalog.h"
#include "tools/asset_gen/gripper_asset.h"
#include "tools/asset_gen/lathe_mesh.h"
#include "tools/asset_gen/number_format.h"
#include "tools/asset_gen/obj_writer.h"
#include "tools/asset_gen/primitive_meshes.h"
#include "tools/asset_gen/stl_writer.h"
#include "tools/asset_gen/ur5_asset.h"
#include "slip_build_info.h"

namespace slip::asset_gen {
namespace {

constexpr double kPi = 3.14159265358979323846;

// every directed edge, with vertices welded by position, has exactly one opposite edge
bool IsClosed(const TriangleMesh& mesh) {
  std::map<std::tuple<double, double, double>, int> weld;
  std::vector<int> id(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    id[i] = weld.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(weld.size()))
                .first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{id[t[k]], id[t[(k + 1) % 3]]}];
  }
  for (const auto& [e, count] : edges) {
    if (count != 1) return false;
    auto back = edges.find({e.second, e.first});
    if (back == edges.end() || back->second != 1) return false;
  }
  return true;
}

TriangleMesh ReadBinaryStl(const std::string& bytes) {
  TriangleMesh mesh;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  for (std::uint32_t i = 0; i < n; ++i) {
    const char* rec = bytes.data() + 84 + 50 * i;
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * k, 12);
      mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    const int b = static_cast<int>(3 * i);
    mesh.triangles.emplace_back(b, b + 1, b + 2);
  }
  return mesh;
}

// positions and faces of an OBJ text (the subset WriteObj emits)
TriangleMesh ParseObj(const std::string& text) {
  TriangleMesh mesh;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) {
      double x, y, z;
      std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
      mesh.vertices.emplace_back(x, y, z);
    } else if (line.rfind("f ", 0) == 0) {
      int a, b, c;
      std::sscanf(line.c_str(), "f %d//%*d %d//%*d %d//%*d", &a, &b, &c);
      mesh.triangles.emplace_back(a - 1, b - 1, c - 1);
    }
  }
  return mesh;
}

// pose of `link` in the root frame of a generated robot, joints at q (by name, default 0)
Eigen::Isometry3d PoseInRoot(const UrdfRobot& robot, const std::string& link,
                             const std::map<std::string, double>& q = {}) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  std::string current = link;
  for (bool found = true; found;) {
    found = false;
    for (const UrdfJoint& j : robot.joints) {
      if (j.child != current) continue;
      const std::string leader = j.mimic_joint ? *j.mimic_joint : j.name;
      const double value =
          q.count(leader) ? q.at(leader) * j.mimic_multiplier + j.mimic_offset : 0.0;
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (j.type == "revolute")
        motion.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
      if (j.type == "prismatic") motion.translation() = value * j.axis;
      X = PoseXyzRpy(j.origin.xyz, j.origin.rpy) * motion * X;
      current = j.parent;
      found = true;
      break;
    }
  }
  return X;
}

Eigen::Isometry3d Dh(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(a, 0.0, d));
  X.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return X;
}

TEST(AssetGenTest, CommittedAssetsMatchTheGenerator) {
  const AssetFiles files = GenerateAllAssets();
  const std::vector<std::string> problems = CompareAssetFiles(files, SLIP_SOURCE_DIR "/assets");
  std::string all;
  for (const std::string& p : problems) all += p + "\n";
  EXPECT_TRUE(problems.empty())
      << all << "regenerate: build/release/tools/asset_gen/slip_asset_gen --out assets";
}

TEST(AssetGenTest, GenerationIsDeterministic) {
  EXPECT_EQ(GenerateAllAssets(), GenerateAllAssets());
}

TEST(AssetGenTest, NumberFormatsAreFixedAndNeverNegativeZero) {
  EXPECT_EQ(Fixed(-1e-9, 6), "0.000000");
  EXPECT_EQ(Fixed(0.089159, 6), "0.089159");
  EXPECT_EQ(Trimmed(0.13585, 6), "0.13585");
  EXPECT_EQ(Trimmed(-0.0, 6), "0");
  EXPECT_EQ(Trimmed(10.0, 6), "10");
  EXPECT_EQ(Trimmed(0.5 * kPi, kAngleDecimals), "1.570796326795");
  EXPECT_EQ(Scientific(0.0), "0");
  EXPECT_EQ(Scientific(1.0 / 3.0), "3.333333e-01");
}

TEST(AssetGenTest, LatheCylinderIsClosedWithTheRightVolume) {
  const double r = 0.03, l = 0.1;
  const ShadedMesh m = MakeRoundedCylinder(r, l, 0.0, 256);
  EXPECT_TRUE(IsClosed(m.mesh));
  EXPECT_EQ(m.normals.size(), m.mesh.vertices.size());
  const MeshMassProperties p = ComputeMassProperties(m.mesh);
  EXPECT_NEAR(p.volume / (kPi * r * r * l), 1.0, 5e-3);
  EXPECT_LT(p.com.norm(), 1e-12);
}

TEST(AssetGenTest, RoundCornersGivesTangentArcs) {
  const std::vector<Eigen::Vector2d> pts =
      RoundCorners({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 0.2, 0.2, 0}, 8);
  for (const Eigen::Vector2d& p : pts) {
    EXPECT_LE(p.x(), 1.0 + 1e-12);
    // points on the lower arc lie at 0.2 from its centre (0.8, 0.2)
    if (p.y() < 0.2 && p.x() > 0.8) {
      EXPECT_NEAR((p - Eigen::Vector2d(0.8, 0.2)).norm(), 0.2, 1e-12);
    }
  }
  EXPECT_NEAR(pts[1].x(), 0.8, 1e-12);
  EXPECT_THROW(RoundCorners({{0, 0}, {1, 0}, {1, 0.1}, {0, 0.1}}, {0, 0.2, 0.2, 0}, 4),
               std::invalid_argument);
}

TEST(AssetGenTest, LatheRejectsBadProfiles) {
  EXPECT_THROW(MakeLathe({{0.01, 0}, {0.01, 1}, {0, 1}}, LatheOptions{}), std::invalid_argument);
  EXPECT_THROW(MakeLathe({{0, 0}, {0, 0.5}, {0.01, 1}, {0, 1}}, LatheOptions{}),
               std::invalid_argument);
}

TEST(AssetGenTest, RoundedBoxIsClosedWithTheRightVolume) {
  const Eigen::Vector3d size(0.06, 0.08, 0.1);
  const double f = 0.01;
  const ShadedMesh m = MakeRoundedBox(size, f, 8);
  EXPECT_TRUE(IsClosed(m.mesh));
  const Eigen::Vector3d in = size - Eigen::Vector3d::Constant(2 * f);
  const double exact = in.prod() + 2 * f * (in.x() * in.y() + in.y() * in.z() + in.x() * in.z()) +
                       kPi * f * f * in.sum() + 4.0 / 3.0 * kPi * f * f * f;
  EXPECT_NEAR(ComputeMassProperties(m.mesh).volume / exact, 1.0, 2e-3);
}

TEST(AssetGenTest, WritersProduceTheExpectedLayout) {
  const ShadedMesh m = MakeRoundedCylinder(0.01, 0.02, 0.0, 8);
  const std::string stl = WriteBinaryStl(m.mesh, "t");
  ASSERT_EQ(stl.size(), 84 + 50 * m.mesh.triangles.size());
  EXPECT_NE(stl.rfind("solid", 0), 0u);
  const TriangleMesh back = ReadBinaryStl(stl);
  EXPECT_NEAR(ComputeMassProperties(back).volume, ComputeMassProperties(m.mesh).volume, 1e-12);
  const std::string obj = WriteObj(m, "t");
  EXPECT_NE(obj.find("\nv 0.010000 0.000000 -0.010000\n"), std::string::npos);
  EXPECT_NE(obj.find("\nf 1//1 "), std::string::npos);
}

TEST(AssetGenTest, Ur5ToolFrameAgreesWithDh) {
  AssetFiles files;
  const UrdfRobot ur5 = AddUr5Asset(files);
  const char* names[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(ur5.joints[i].name, names[i]);
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  for (int trial = 0; trial < 200; ++trial) {
    std::map<std::string, double> q;
    Eigen::Isometry3d X_dh(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()));
    for (int i = 0; i < 6; ++i) {
      const double qi = trial == 0 ? 0.0 : 2.0 * kPi * std::sin(1.7 * trial + 2.3 * i);
      q[names[i]] = qi;
      X_dh = X_dh * Dh(qi, d[i], a[i], alpha[i]);
    }
    const Eigen::Isometry3d X_urdf = PoseInRoot(ur5, "tool0", q);
    EXPECT_LT((X_urdf.translation() - X_dh.translation()).norm(), 1e-9);
    EXPECT_LT((X_urdf.linear() - X_dh.linear()).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(AssetGenTest, GripperPadFramesFaceEachOther) {
  AssetFiles files;
  const UrdfRobot g = AddGripperAsset(files);
  for (double q : {0.0, 0.0425}) {
    const Eigen::Isometry3d X0 = PoseInRoot(g, "pad_0", {{"finger_joint", q}});
    const Eigen::Isometry3d X1 = PoseInRoot(g, "pad_1", {{"finger_joint", q}});
    EXPECT_TRUE(X0.translation().isApprox(Eigen::Vector3d(0, 0.0425 - q, 0.145), 1e-12));
    EXPECT_TRUE(X1.translation().isApprox(Eigen::Vector3d(0, -0.0425 + q, 0.145), 1e-12));
    EXPECT_TRUE(X0.linear().col(2).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
    EXPECT_TRUE(X1.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
    EXPECT_TRUE(X0.linear().col(1).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
    EXPECT_TRUE(X1.linear().col(1).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
    EXPECT_TRUE(X0.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  }
}

TEST(AssetGenTest, ObjectsMatchTableOne) {
  std::vector<ObjectSummary> objects;
  const AssetFiles files = GenerateAllAssets(&objects);
  const char* ids[8] = {"train_a",  "train_b",  "object_3", "object_4",
                        "object_5", "object_6", "object_7", "object_8"};
  const double mass[8] = {0.519, 0.099, 0.174, 0.119, 0.124, 0.121, 0.194, 0.104};
  const double radius[8] = {0.046, 0.016, 0.032, 0.020, 0.022, 0.038, 0.021, 0.025};
  ASSERT_EQ(objects.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const ObjectSummary& o = objects[i];
    EXPECT_EQ(o.id, ids[i]);
    EXPECT_EQ(o.mass, mass[i]);
    EXPECT_EQ(o.surface_radius, radius[i]);
    EXPECT_GE(o.com_distance, 0.03);
    EXPECT_LE(o.com_distance, 0.10);
    EXPECT_GT(o.density, 100.0);
    EXPECT_LT(o.density, 1500.0);
    const std::string stem = std::string("objects/") + ids[i] + "/";
    ASSERT_EQ(files.count(stem + ids[i] + ".urdf"), 1u);
    ASSERT_EQ(files.count(stem + ids[i] + ".contact.yaml"), 1u);

    // the collision hull reaches exactly the half width at the grasp along the grasp axis (x):
    // the surface radius for the lathe objects, 30 mm for the Training A prism (whose faces are
    // curved with the 46 mm surface radius: a 92 mm cylinder would not fit the 85 mm stroke)
    const TriangleMesh hull = ReadBinaryStl(files.at(stem + "meshes/" + ids[i] + "_collision.stl"));
    EXPECT_TRUE(IsClosed(hull));
    double max_x = 0.0;
    for (const Eigen::Vector3d& v : hull.vertices) max_x = std::max(max_x, v.x());
    EXPECT_NEAR(max_x, i == 0 ? 0.030 : o.surface_radius, 1e-6) << ids[i];
    EXPECT_GT(ComputeMassProperties(hull).volume, 0.0);
  }
  EXPECT_NEAR(objects[0].com_distance, 0.085, 1e-9);
}

TEST(AssetGenTest, VisualMeshesFaceOutwardAndObjectsSitOnTheirCom) {
  std::vector<ObjectSummary> objects;
  const AssetFiles files = GenerateAllAssets(&objects);
  int count = 0;
  for (const auto& [path, bytes] : files) {
    if (path.size() < 4 || path.compare(path.size() - 4, 4, ".obj") != 0) continue;
    ++count;
    const TriangleMesh mesh = ParseObj(bytes);
    ASSERT_FALSE(mesh.triangles.empty()) << path;
    EXPECT_GT(ComputeMassProperties(mesh).volume, 0.0) << path;
  }
  EXPECT_EQ(count, 14 + 4 + 8);
  for (const ObjectSummary& o : objects) {
    const std::string path = "objects/" + o.id + "/meshes/" + o.id + "_visual.obj";
    const TriangleMesh mesh = ParseObj(files.at(path));
    EXPECT_TRUE(IsClosed(mesh)) << path;
    EXPECT_LT(ComputeMassProperties(mesh).com.norm(), 2e-6) << path;
  }
}

}  // namespace
}  // namespace slip::asset_gen

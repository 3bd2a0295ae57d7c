// URDF loading: what is read, and every bad input on its exact one-line message.

#include "engine/sim/urdf_loader.h"

#include <gtest/gtest.h>

#include "engine/core/config_error.h"
#include "tests/support/inline_urdf.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using testing::Inertial;
using testing::TempDir;

const std::string kArm =
    "<robot name=\"two_link\">\n"
    "  <link name=\"base\"/>\n"
    "  <joint name=\"shoulder\" type=\"revolute\">\n"
    "    <parent link=\"base\"/><child link=\"upper\"/>\n"
    "    <origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/><axis xyz=\"0 0 2\"/>\n"
    "    <limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>\n"
    "    <dynamics damping=\"0.1\" friction=\"0.2\"/>\n"
    "  </joint>\n"
    "  <link name=\"upper\">" + Inertial(1.0, "0 0 0.1", 0.01, 0.01, 0.002) + "\n" +
    "    <collision><geometry><box size=\"0.1 0.1 0.2\"/></geometry></collision></link>\n"
    "  <joint name=\"slider\" type=\"prismatic\">\n"
    "    <parent link=\"upper\"/><child link=\"finger\"/><axis xyz=\"1 0 0\"/>\n"
    "    <limit lower=\"0\" upper=\"0.04\" effort=\"100\" velocity=\"0.1\"/>\n"
    "  </joint>\n"
    "  <link name=\"finger\">" + Inertial(0.1, "0 0 0", 1e-5, 1e-5, 1e-5) + "</link>\n"
    "  <joint name=\"twin\" type=\"prismatic\">\n"
    "    <parent link=\"upper\"/><child link=\"finger2\"/><axis xyz=\"-1 0 0\"/>\n"
    "    <limit lower=\"0\" upper=\"0.04\" effort=\"100\" velocity=\"0.1\"/>\n"
    "    <mimic joint=\"slider\" multiplier=\"1\" offset=\"0\"/>\n"
    "  </joint>\n"
    "  <link name=\"finger2\">" + Inertial(0.1, "0 0 0", 1e-5, 1e-5, 1e-5) + "</link>\n"
    "  <joint name=\"tip_joint\" type=\"fixed\"><parent link=\"finger\"/><child link=\"tip\"/>"
    "<origin xyz=\"0 0 0.05\"/></joint>\n"
    "  <link name=\"tip\"/>\n"
    "</robot>\n";

TEST(UrdfLoaderTest, ReadsLinksJointsLimitsMimicAndInertia) {
  const auto m = LoadUrdfString(kArm, "arm.urdf");
  EXPECT_EQ(m->name, "two_link");
  ASSERT_EQ(m->links.size(), 5u);
  ASSERT_EQ(m->joints.size(), 4u);
  EXPECT_EQ(m->links[m->root].name, "base");
  const JointModel& shoulder = m->joints[m->FindJoint("shoulder")];
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_TRUE(shoulder.axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalised
  EXPECT_DOUBLE_EQ(shoulder.lower, -1.0);
  EXPECT_DOUBLE_EQ(shoulder.effort_limit, 10.0);
  EXPECT_DOUBLE_EQ(shoulder.damping, 0.1);
  EXPECT_DOUBLE_EQ(shoulder.X_PJ.translation().z(), 0.1);
  const JointModel& twin = m->joints[m->FindJoint("twin")];
  ASSERT_TRUE(twin.mimic.has_value());
  EXPECT_EQ(twin.mimic->joint, "slider");
  EXPECT_EQ(m->MovableJoints().size(), 3u);
  EXPECT_DOUBLE_EQ(m->TotalMass(), 1.2);
  EXPECT_DOUBLE_EQ(m->MovingMass(), 1.2);
  // parents come before children
  for (const JointModel& j : m->joints) EXPECT_LT(j.parent, j.child);
  // forward kinematics of the tip frame
  std::vector<double> q(m->joints.size(), 0.0);
  q[m->FindJoint("slider")] = 0.03;
  const Eigen::Vector3d tip = m->LinkPoseInRoot(m->FindLink("tip"), q).translation();
  EXPECT_TRUE(tip.isApprox(Eigen::Vector3d(0.03, 0, 0.15))) << tip.transpose();
}

// each case: a file, and the exact message it must produce
struct BadCase {
  const char* name;
  std::string xml;
  std::string expected;  // with FILE standing for the path
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
    text.replace(p, from.size(), to);
  return text;
}

std::string OneLink(const std::string& body) { return "<robot name=\"r\">\n" + body + "\n</robot>\n"; }

const std::string kLinkA = "<link name=\"a\"/>\n";
const std::string kLinkB = "<link name=\"b\">" + Inertial(1.0, "0 0 0", 0.1, 0.1, 0.1) + "</link>\n";

class BadUrdfTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadUrdfTest, GivesOneExactLine) {
  TempDir dir;
  const std::string file = dir.Write("robot.urdf", GetParam().xml);
  dir.Write("empty.stl", "");
  dir.Write("garbage.stl", "this is not a mesh at all \x01\x02\x03");
  try {
    LoadUrdf(file);
    FAIL() << "no error for " << GetParam().name;
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), Replace(GetParam().expected, "FILE", file));
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

std::string Joint(const std::string& type, const std::string& extra = "") {
  return "<joint name=\"j\" type=\"" + type + "\"><parent link=\"a\"/><child link=\"b\"/>" + extra + "</joint>\n";
}
const std::string kLimit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";

std::string MeshLink(const std::string& filename) {
  return "<link name=\"b\">" + Inertial(1.0, "0 0 0", 0.1, 0.1, 0.1) +
         "<visual><geometry><mesh filename=\"" + filename + "\"/></geometry></visual></link>\n";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadUrdfTest,
    ::testing::Values(
        BadCase{"malformed_xml", "<robot name=\"r\">\n<link name=\"a\">\n</robot>\n",
                "FILE:3: malformed XML: Error reading end tag.: check that every tag is closed and every "
                "attribute is quoted"},
        BadCase{"not_a_robot", "<model name=\"r\"/>\n", "FILE:1: no <robot> root element: a URDF starts with "
                                                        "<robot name=\"...\">"},
        BadCase{"unknown_joint_type", OneLink(kLinkA + kLinkB + Joint("hinge")),
                "FILE:4: joint 'j': unknown joint type 'hinge': use fixed, revolute, continuous or prismatic"},
        BadCase{"floating_joint", OneLink(kLinkA + kLinkB + Joint("floating")),
                "FILE:4: joint 'j': unsupported joint type 'floating': slipsim supports fixed, revolute, "
                "continuous and prismatic; load a free object as its own URDF"},
        BadCase{"moving_link_without_inertial",
                OneLink(kLinkA + "<link name=\"b\"/>\n" + Joint("revolute", kLimit)),
                "FILE:3: link 'b': moving link without <inertial>: links after a revolute joint need mass and "
                "inertia; only links fixed to a parent may be massless frames"},
        BadCase{"zero_mass",
                OneLink(kLinkA + "<link name=\"b\">" + Inertial(0.0, "0 0 0", 0.1, 0.1, 0.1) + "</link>\n" +
                        Joint("continuous")),
                "FILE:3: link 'b': non-positive mass 0: mass must be a finite number > 0 kg; "
                "drop <inertial> for a massless frame"},
        BadCase{"negative_mass",
                OneLink(kLinkA + "<link name=\"b\">" + Inertial(-2.0, "0 0 0", 0.1, 0.1, 0.1) + "</link>\n" +
                        Joint("continuous")),
                "FILE:3: link 'b': non-positive mass -2: mass must be a finite number > 0 kg; drop <inertial> "
                "for a massless frame"},
        BadCase{"missing_parent_link",
                OneLink(kLinkB + "<joint name=\"j\" type=\"fixed\"><parent link=\"nowhere\"/><child "
                                 "link=\"b\"/></joint>"),
                "FILE:3: joint 'j': parent link 'nowhere' does not exist: check the link name"},
        BadCase{"revolute_without_limit", OneLink(kLinkA + kLinkB + Joint("revolute")),
                "FILE:4: joint 'j': revolute joint without <limit lower upper>: add <limit lower=\"...\" "
                "upper=\"...\" effort=\"...\" velocity=\"...\"/>"},
        BadCase{"inertia_triangle_inequality",
                OneLink(kLinkA + "<link name=\"b\">" + Inertial(1.0, "0 0 0", 0.1, 0.1, 0.5) + "</link>\n" +
                        Joint("continuous")),
                "FILE:3: link 'b': inertia violates the triangle inequality: no real body has these principal "
                "moments; check ixx, iyy, izz"},
        BadCase{"mimic_of_unknown_joint",
                OneLink(kLinkA + kLinkB + Joint("continuous", "<mimic joint=\"ghost\"/>")),
                "FILE:4: joint 'j': mimic joint 'ghost' does not exist: mimic names another joint of this robot"},
        BadCase{"mesh_path_does_not_resolve",
                OneLink(kLinkA + MeshLink("package://nosuchpkg/meshes/x.stl") + Joint("continuous")),
                "FILE:3: link 'b': mesh path 'package://nosuchpkg/meshes/x.stl' does not resolve: package:// is "
                "searched upward from the URDF's folder and in $SLIPSIM_PACKAGE_PATH"},
        BadCase{"relative_mesh_missing", OneLink(kLinkA + MeshLink("meshes/missing.obj") + Joint("continuous")),
                "FILE:3: link 'b': mesh path 'meshes/missing.obj' does not resolve: relative paths are relative "
                "to the URDF's folder"},
        BadCase{"duplicate_link", OneLink(kLinkA + kLinkA),
                "FILE:3: link 'a': duplicate link name: link names must be unique"},
        BadCase{"nan_in_an_inertial_origin",
                OneLink("<link name=\"b\">" + Inertial(1.0, "nan 0 0", 0.1, 0.1, 0.1) + "</link>"),
                "FILE:2: link 'b': attribute 'xyz' of <origin> is 'nan 0 0': not a finite number: every number in a "
                "URDF must be finite (SI units: m, rad, kg, kg m^2)"},
        BadCase{"infinite_box_size",
                OneLink(kLinkA + "<link name=\"b\">" + Inertial(1.0, "0 0 0", 0.1, 0.1, 0.1) +
                        "\n<collision><geometry><box size=\"0.1 inf 0.1\"/></geometry></collision></link>"),
                "FILE:4: link 'b': attribute 'size' of <box> is '0.1 inf 0.1': not a finite number: every number in a "
                "URDF must be finite (SI units: m, rad, kg, kg m^2)"},
        BadCase{"overflowing_joint_limit", OneLink(kLinkA + kLinkB + Joint("revolute", "<limit lower=\"-1\" upper=\"1e999\"/>")),
                "FILE:4: joint 'j': attribute 'upper' of <limit> is '1e999': not a finite number: every number in a "
                "URDF must be finite (SI units: m, rad, kg, kg m^2)"},
        BadCase{"free_body_without_mass", OneLink(kLinkA),
                "FILE:2: link 'a': free body without mass: a single-body object needs an <inertial> with mass "
                "> 0"}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) { return std::string(param_info.param.name); });

TEST(UrdfLoaderTest, MissingFile) {
  try {
    LoadUrdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.urdf: file not found: check the path");
  }
}

TEST(UrdfLoaderTest, BrokenAndEmptyMeshesNameTheLinkAndTheMesh) {
  TempDir dir;
  dir.Write("empty.stl", "");
  dir.Write("garbage.stl", "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n");
  for (const std::string mesh : {"empty.stl", "garbage.stl"}) {
    const std::string file = dir.Write("robot.urdf", OneLink(kLinkA + MeshLink(mesh) + Joint("continuous")));
    try {
      LoadUrdf(file);
      FAIL() << mesh;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      const std::string prefix = file + ":3: link 'b': " + dir.Path(mesh) + ": ";
      EXPECT_EQ(what.substr(0, prefix.size()), prefix) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
}

TEST(UrdfLoaderTest, ResolvesPackageUrisUpwardFromTheUrdf) {
  TempDir dir;
  dir.Write("mypkg/meshes/tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string file = dir.Write(
      "mypkg/urdf/robot.urdf",
      OneLink("<link name=\"b\">" + Inertial(1.0, "0 0 0", 0.1, 0.1, 0.1) +
              "<collision><geometry><mesh filename=\"package://mypkg/meshes/tet.obj\" scale=\"2 2 2\"/></geometry>"
              "</collision></link>"));
  const auto m = LoadUrdf(file);
  const Geometry& g = m->links[0].collisions[0].geometry;
  EXPECT_EQ(g.mesh_file, dir.Path("mypkg/meshes/tet.obj"));
  ASSERT_TRUE(g.mesh);
  EXPECT_NEAR(g.mesh->aabb_max.x(), 2.0, 1e-12);
}

TEST(UrdfLoaderTest, ContactSidecarSetsTheMaterialAndRejectsUnknownKeys) {
  TempDir dir;
  const std::string body = OneLink("<link name=\"b\">" + Inertial(1.0, "0 0 0", 0.1, 0.1, 0.1) + "</link>");
  const std::string file = dir.Write("obj.urdf", body);
  dir.Write("obj.contact.yaml",
            "format: slipsim-contact-1\nlinks:\n  b:\n    lateral_friction: 0.7\n    spinning_friction_m: 0.004\n"
            "    patch_length_mm: 20\n    deformable: true\n");
  const auto m = LoadUrdf(file);
  EXPECT_DOUBLE_EQ(m->links[0].material.lateral_friction, 0.7);
  EXPECT_DOUBLE_EQ(m->links[0].material.spinning_friction, 0.004);
  EXPECT_DOUBLE_EQ(m->links[0].material.patch_length, 0.02);
  EXPECT_TRUE(m->links[0].material.deformable);

  const std::string sidecar =
      dir.Write("obj.contact.yaml", "format: slipsim-contact-1\nlinks:\n  b:\n    friction: 0.7\n");
  try {
    LoadUrdf(file);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              sidecar + ":4: key 'friction': unknown key in 'b': expected one of contact_damping_n_s_per_m, "
                        "contact_stiffness_n_per_m, deformable, lateral_friction, patch_length_mm, patch_width_mm, "
                        "restitution, rolling_friction_m, rubber, spinning_friction_m");
  }
  dir.Write("obj.contact.yaml", "format: slipsim-contact-1\nlinks:\n  b:\n    lateral_friction: -1\n");
  EXPECT_THROW(LoadUrdf(file), ConfigError);
  dir.Write("obj.contact.yaml", "format: slipsim-contact-1\nlinks:\n  nolink:\n    lateral_friction: 1\n");
  EXPECT_THROW(LoadUrdf(file), ConfigError);
}

}  // namespace
}  // namespace slip

// Objects users bring: the grasp frame, surface radius and material inferred for a plain URDF,
// a sidecar overriding them key by key, and the one-line errors of objects that cannot be grasped.

#include "engine/sim/object_defaults.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/core/config_error.h"
#include "engine/core/pivot_model.h"
#include "engine/sim/robot_model.h"
#include "engine/sim/urdf_loader.h"
#include "tests/support/inline_urdf.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using testing::Inertial;
using testing::Num;
using testing::TempDir;

// a uniform solid cylinder of radius r and length l [m], mass m [kg], its axis along the link's z
// (or, turned, along x)
std::string Cylinder(double m, double r, double l, bool along_x = false) {
  const double axial = 0.5 * m * r * r, transverse = m * (3 * r * r + l * l) / 12.0;
  const std::string geometry = "<geometry><cylinder radius=\"" + Num(r) + "\" length=\"" + Num(l) + "\"/></geometry>";
  const std::string origin = along_x ? "<origin xyz=\"0 0 0\" rpy=\"0 1.5707963267948966 0\"/>" : "";
  return "<robot name=\"can\"><link name=\"body\">" +
         (along_x ? Inertial(m, "0 0 0", axial, transverse, transverse) : Inertial(m, "0 0 0", transverse, transverse, axial)) +
         "<collision>" + origin + geometry + "</collision></link></robot>\n";
}

std::string Box(double m, double x, double y, double z) {
  return "<robot name=\"box\"><link name=\"body\">" +
         Inertial(m, "0 0 0", m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12) +
         "<collision><geometry><box size=\"" + Num(x) + " " + Num(y) + " " + Num(z) + "\"/></geometry></collision>"
         "</link></robot>\n";
}

bool Has(const std::vector<std::string>& keys, const std::string& key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::string ErrorOf(const std::string& file, const ObjectDefaults& d = {}) {
  try {
    LoadObjectUrdf(file, d);
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.what();
  }
  return "no error";
}

TEST(ObjectDefaultsTest, PlainCylinderGetsAGraspFrameBelowTheComAcrossTheBody) {
  TempDir dir;
  const std::string file = dir.Write("can.urdf", Cylinder(0.12, 0.025, 0.15));
  ObjectDefaults d;
  d.grasp_offset = 0.035;
  const auto m = LoadObjectUrdf(file, d);
  ASSERT_TRUE(m->object);
  const ObjectInfo& o = *m->object;
  EXPECT_EQ(o.id, "can");
  EXPECT_EQ(o.material, "plastic");
  const int grasp = m->FindLink(o.grasp_frame);
  ASSERT_GE(grasp, 0);
  const Eigen::Isometry3d X = m->LinkPoseInRoot(grasp);
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(0, 0, -0.035), 1e-12)) << X.translation().transpose();
  EXPECT_TRUE(X.linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));  // the long axis, toward the COM
  EXPECT_NEAR(X.linear().col(0).z(), 0.0, 1e-12);                     // the grasp axis across it
  EXPECT_NEAR(o.width, 0.050, 1e-4);
  EXPECT_NEAR(o.surface_radius, 0.025, 5e-5);
  EXPECT_NEAR(o.com_distance, 0.035, 1e-9);
  EXPECT_DOUBLE_EQ(o.mass, 0.12);
  // the preset's material with the Hertz patch on that radius, torsion derived from the patch
  const ContactMaterial& mat = m->links[m->root].material;
  EXPECT_DOUBLE_EQ(mat.lateral_friction, 0.65);
  EXPECT_DOUBLE_EQ(mat.patch_length, 0.020);
  EXPECT_NEAR(mat.patch_width, PresetPatchWidth(*FindMaterialPreset("plastic"), o.surface_radius), 1e-5);
  EXPECT_DOUBLE_EQ(mat.patch_width, 0.00488);  // 2 sqrt(4 F R / (pi L E*)) at 10 N, R 25 mm, to 0.01 mm
  EXPECT_DOUBLE_EQ(mat.spinning_friction, mat.lateral_friction * RectangleMeanRadius(mat.patch_width, mat.patch_length));
  EXPECT_FALSE(o.deformable);
  for (const char* key : {"grasp_xyz_mm", "grasp_rpy_deg", "surface_radius_mm", "material", "deformable"})
    EXPECT_TRUE(Has(o.inferred, key)) << key;
  EXPECT_EQ(o.material_inferred.size(), SidecarMaterialKeys().size());
  EXPECT_FALSE(InferredValues(*m).empty());
}

TEST(ObjectDefaultsTest, LongAxisIsTheSmallestPrincipalMomentAndTheGraspAxisTheNarrowerSide) {
  TempDir dir;
  const auto x_long = LoadObjectUrdf(dir.Write("x.urdf", Cylinder(0.1, 0.02, 0.16, true)), ObjectDefaults{});
  const Eigen::Isometry3d X = x_long->LinkPoseInRoot(x_long->FindLink("grasp"));
  // 35 mm below the COM, not the default 30: there its far end would reach sqrt(50^2 + 20^2) =
  // 53.9 mm from the grasp axis, past the palm less its margin (50 mm); at 35 mm, 49.2 mm
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(-0.035, 0, 0), 1e-9)) << X.translation().transpose();
  EXPECT_TRUE(X.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_NEAR(x_long->object->surface_radius, 0.020, 5e-5);

  // a 60 x 40 mm section: the pads close across the 40 mm
  const auto box = LoadObjectUrdf(dir.Write("box.urdf", Box(0.2, 0.06, 0.04, 0.15)), ObjectDefaults{});
  const Eigen::Isometry3d B = box->LinkPoseInRoot(box->FindLink("grasp"));
  EXPECT_TRUE(B.linear().col(0).cwiseAbs().isApprox(Eigen::Vector3d::UnitY(), 1e-9)) << B.linear();
  // (rays on a box see Bullet's 1 mm collision margin outside each face)
  EXPECT_NEAR(box->object->width, 0.040, 0.0021);
}

TEST(ObjectDefaultsTest, ALongCylinderIsGraspedFartherFromItsComSoItsFarEndClearsThePalm) {
  TempDir dir;
  auto grasp_z = [](const RobotModel& m) { return m.LinkPoseInRoot(m.FindLink(m.object->grasp_frame)).translation().z(); };
  // 70 x 200 mm: 30 mm below the COM its far end reaches sqrt(70^2 + 35^2) = 78 mm from the grasp
  // axis, past the palm (55 mm behind the pads); the first whole mm with sqrt((100 - d)^2 + 35^2)
  // <= 55 - 5 mm is d = 65 (64.3 mm)
  const std::string long_file = dir.Write("long.urdf", Cylinder(0.05, 0.035, 0.2));
  const auto long_can = LoadObjectUrdf(long_file, ObjectDefaults{});
  EXPECT_NEAR(grasp_z(*long_can), -0.065, 1e-9);
  EXPECT_NEAR(long_can->object->com_distance, 0.065, 1e-9);     // the lever only grows
  EXPECT_NEAR(long_can->object->surface_radius, 0.035, 5e-5);
  const std::string& note = long_can->object->grasp_note;
  EXPECT_EQ(note.find("moved to 65 mm below the COM (default 30 mm): its far end reached 78."), 0u) << note;
  EXPECT_NE(note.find("more than the gripper's palm (55.0 mm behind the pads) less 5.0 mm; now 4"), std::string::npos) << note;
  EXPECT_NE(InferredValues(*long_can)[1].find("grasp frame at (0, 0, -65) mm in link 'body'"), std::string::npos);
  EXPECT_NE(InferredValues(*long_can)[1].find(note), std::string::npos);
  // an offset given explicitly wins
  ObjectDefaults given;
  given.grasp_offset = kDefaultGraspOffset;
  const auto as_given = LoadObjectUrdf(long_file, given);
  EXPECT_NEAR(grasp_z(*as_given), -0.030, 1e-9);
  EXPECT_EQ(as_given->object->grasp_note, "");
  // 70 x 100 mm: its far end reaches sqrt(20^2 + 35^2) = 40 mm: the default stays
  const auto short_can = LoadObjectUrdf(dir.Write("short.urdf", Cylinder(0.2, 0.035, 0.1)), ObjectDefaults{});
  EXPECT_NEAR(grasp_z(*short_can), -0.030, 1e-9);
  EXPECT_EQ(short_can->object->grasp_note, "");
  // a palm 20 mm behind the pads: nothing 35 mm wide clears it with the pads on the body
  ObjectDefaults tight;
  tight.palm_distance = 0.020;
  const auto kept = LoadObjectUrdf(long_file, tight);
  EXPECT_NEAR(grasp_z(*kept), -0.030, 1e-9);
  EXPECT_EQ(kept->object->grasp_note.find("kept 30 mm below the COM: its far end reached 78."), 0u) << kept->object->grasp_note;
  EXPECT_NE(kept->object->grasp_note.find("no grasp farther from the COM clears it"), std::string::npos);
}

TEST(ObjectDefaultsTest, MaterialPresetsAndDeformableObjects) {
  TempDir dir;
  const std::string file = dir.Write("towel.urdf", Cylinder(0.12, 0.035, 0.15));
  ObjectDefaults d;
  d.material = "foam";
  const auto m = LoadObjectUrdf(file, d);
  EXPECT_TRUE(m->object->deformable);
  EXPECT_DOUBLE_EQ(m->links[m->root].material.lateral_friction, 0.8);
  EXPECT_DOUBLE_EQ(m->links[m->root].material.patch_width, 0.012);
  EXPECT_EQ(MaterialPresetNames(), "plastic, metal, cardboard, foam");
  d.material = "jelly";
  EXPECT_EQ(ErrorOf(file, d), file + ": unknown material preset 'jelly': use one of plastic, metal, cardboard, foam");
}

TEST(ObjectDefaultsTest, ASidecarOverridesEachValueItGives) {
  TempDir dir;
  const std::string file = dir.Write("can.urdf", Cylinder(0.12, 0.025, 0.15));
  dir.Write("can.contact.yaml",
            "format: slipsim-contact-1\nlinks:\n  body:\n    lateral_friction: 0.9\nobject:\n  material: metal\n"
            "  surface_radius_mm: 20\n  grasp_xyz_mm: [0, 0, -40]\n");
  const auto m = LoadObjectUrdf(file, ObjectDefaults{});
  const ObjectInfo& o = *m->object;
  EXPECT_DOUBLE_EQ(m->links[m->root].material.lateral_friction, 0.9);  // the sidecar's
  EXPECT_DOUBLE_EQ(m->links[m->root].material.patch_length, 0.020);    // the metal preset's
  EXPECT_EQ(o.material, "metal");
  EXPECT_DOUBLE_EQ(o.surface_radius, 0.020);
  EXPECT_TRUE(m->LinkPoseInRoot(m->FindLink(o.grasp_frame)).translation().isApprox(Eigen::Vector3d(0, 0, -0.04)));
  EXPECT_FALSE(Has(o.inferred, "surface_radius_mm"));
  EXPECT_FALSE(Has(o.inferred, "grasp_xyz_mm"));
  EXPECT_TRUE(Has(o.inferred, "grasp_rpy_deg"));
  EXPECT_FALSE(Has(o.material_inferred, "lateral_friction"));
  EXPECT_TRUE(Has(o.material_inferred, "patch_width_mm"));
}

TEST(ObjectDefaultsTest, AUrdfGraspLinkIsUsedAndBundledObjectsAreUnchanged) {
  TempDir dir;
  const std::string file = dir.Write(
      "tube.urdf", "<robot name=\"tube\"><link name=\"body\">" + Inertial(0.1, "0 0 0", 2e-4, 2e-4, 1.3e-5) +
                       "<collision><geometry><cylinder radius=\"0.016\" length=\"0.16\"/></geometry></collision></link>"
                       "<link name=\"grasp\"/><joint name=\"g\" type=\"fixed\"><parent link=\"body\"/><child link=\"grasp\"/>"
                       "<origin xyz=\"0 0 -0.05\"/></joint></robot>\n");
  const auto m = LoadObjectUrdf(file, ObjectDefaults{});
  EXPECT_EQ(m->object->grasp_frame, "grasp");
  EXPECT_EQ(m->links.size(), 2u);  // no link added
  EXPECT_NEAR(m->object->surface_radius, 0.016, 5e-5);
}

TEST(ObjectDefaultsTest, ObjectsThatCannotBeGraspedSayWhy) {
  TempDir dir;
  const std::string wide = dir.Write("wide.urdf", Cylinder(0.3, 0.045, 0.2));
  EXPECT_EQ(ErrorOf(wide), wide + ": link 'body': 90.0 mm wide across the grasp axis at the grasp frame, more than the "
                                  "gripper's 85.0 mm stroke: grasp it where it is narrower (--grasp-offset-mm or the "
                                  "grasp pose in the sidecar) or scale the model");
  const std::string can = dir.Write("can.urdf", Cylinder(0.12, 0.025, 0.15));
  ObjectDefaults far;
  far.grasp_offset = 0.2;
  EXPECT_EQ(ErrorOf(can, far).find(can + ": link 'body': the grasp frame at (0.0, 0.0, -200.0) mm in the body link lies "
                                         "outside the body"),
            0u);
  EXPECT_NE(ErrorOf(can, far).find("reaches 75.0 mm below the COM"), std::string::npos) << ErrorOf(can, far);
  const std::string sidecar = dir.Write("can.contact.yaml", "format: slipsim-contact-1\nobject:\n  grasp_xyz_mm: [60, 0, 0]\n");
  EXPECT_NE(ErrorOf(can).find(sidecar + ": key 'grasp_xyz_mm': the grasp frame at (60.0, 0.0, 0.0) mm"), std::string::npos)
      << ErrorOf(can);
  const std::string frame = dir.Write("frame.urdf", "<robot name=\"f\"><link name=\"body\">" +
                                                        Inertial(0.1, "0 0 0", 1e-4, 1e-4, 1e-4) + "</link></robot>\n");
  EXPECT_EQ(ErrorOf(frame), frame + ": link 'body': no <collision> geometry to grasp: add a collision box, cylinder, "
                                    "sphere or mesh");
}

}  // namespace
}  // namespace slip

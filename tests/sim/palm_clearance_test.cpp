// The gripper's palm distance read from its URDF, and the collision geometry's extent along a
// direction that the palm-clearance rule of inferred grasps measures objects with.

#include "engine/sim/palm_clearance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/config_error.h"
#include "engine/sim/robot_model.h"
#include "engine/sim/urdf_loader.h"
#include "tests/support/inline_urdf.h"
#include "tests/support/temp_dir.h"

namespace slip {
namespace {

using testing::Inertial;
using testing::TempDir;

// a two-finger gripper: the base a box `base_top` [m] tall from its origin, the pads 145 mm in
// front of it along z, closing along y
std::string Gripper(double base_top) {
  const std::string base = "<collision><origin xyz=\"0 0 " + testing::Num(0.5 * base_top) +
                           "\"/><geometry><box size=\"0.06 0.08 " + testing::Num(base_top) + "\"/></geometry></collision>";
  std::string urdf = "<robot name=\"g\"><link name=\"base\">" + Inertial(0.5, "0 0 0.04", 1e-3, 1e-3, 1e-3) + base + "</link>";
  for (int i = 0; i < 2; ++i) {
    const std::string n = std::to_string(i), y = i == 0 ? "0.02" : "-0.02";
    urdf += "<link name=\"finger_" + n + "\">" + Inertial(0.05, "0 0 0", 1e-5, 1e-5, 1e-5) + "</link><link name=\"pad_" + n +
            "\"/><joint name=\"finger_" + n + "_joint\" type=\"prismatic\"><parent link=\"base\"/><child link=\"finger_" + n +
            "\"/><origin xyz=\"0 " + y + " 0.145\"/><axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"0.02\" effort=\"10\" "
            "velocity=\"0.1\"/></joint><joint name=\"pad_" + n + "_joint\" type=\"fixed\"><parent link=\"finger_" + n +
            "\"/><child link=\"pad_" + n + "\"/></joint>";
  }
  return urdf + "</robot>\n";
}

TEST(PalmClearanceTest, TheBundledGrippersPalmIsItsBaseBoxFaceBehindThePads) {
  // robotiq_2f85_tactile.urdf: pads at z = 145 mm, the base's collision box 78 mm tall centred at 51 mm
  EXPECT_NEAR(BundledGripperPalmDistance(), 0.145 - (0.051 + 0.039), 1e-12);
}

TEST(PalmClearanceTest, PalmDistanceOfAGripperUrdfAndABaseThatReachesPastThePads) {
  TempDir dir;
  UrdfLoadOptions options;
  options.load_contact_sidecar = false;
  EXPECT_NEAR(GripperPalmDistance(*LoadUrdf(dir.Write("g.urdf", Gripper(0.1)), options)), 0.045, 1e-12);
  const std::string bad = dir.Write("bad.urdf", Gripper(0.16));
  try {
    GripperPalmDistance(*LoadUrdf(bad, options));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": link 'base': the base's collision geometry reaches 15.0 mm past the pads: "
                                           "the palm must lie behind the pads");
  }
}

TEST(PalmClearanceTest, CollisionSupportOfBoxesCylindersAndSpheres) {
  TempDir dir;
  const std::string urdf =
      "<robot name=\"o\"><link name=\"body\">" + Inertial(0.1, "0 0 0", 1e-4, 1e-4, 1e-4) +
      "<collision><origin xyz=\"0 0 0.1\" rpy=\"1.5707963267948966 0 0\"/><geometry><cylinder radius=\"0.02\" "
      "length=\"0.1\"/></geometry></collision><collision><origin xyz=\"0.05 0 0\"/><geometry><box size=\"0.02 0.04 "
      "0.06\"/></geometry></collision><collision><origin xyz=\"0 0 -0.1\"/><geometry><sphere radius=\"0.03\"/>"
      "</geometry></collision></link></robot>\n";
  const auto m = LoadUrdf(dir.Write("o.urdf", urdf));
  EXPECT_NEAR(CollisionSupport(*m, Eigen::Vector3d::UnitZ()), 0.12, 1e-12);    // the cylinder's side
  EXPECT_NEAR(CollisionSupport(*m, Eigen::Vector3d::UnitY()), 0.05, 1e-12);    // its end (turned to y)
  EXPECT_NEAR(CollisionSupport(*m, Eigen::Vector3d::UnitX()), 0.06, 1e-12);    // the box
  EXPECT_NEAR(CollisionSupport(*m, -Eigen::Vector3d::UnitZ()), 0.13, 1e-12);   // the sphere
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 0, 1).normalized();
  EXPECT_NEAR(CollisionSupport(*m, diagonal), 0.1 / std::sqrt(2.0) + 0.02, 1e-12);  // the cylinder's side
}

}  // namespace
}  // namespace slip

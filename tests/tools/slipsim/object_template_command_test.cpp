// `slipsim object-template`: the sidecar it writes for a plain URDF, read back, gives the very
// same object (material, grasp frame, surface radius) as the inferred defaults.

#include "tools/slipsim/object_template_command.h"

#include <gtest/gtest.h>

#include "engine/sim/object_defaults.h"
#include "engine/sim/robot_model.h"
#include "tests/support/inline_urdf.h"
#include "tests/support/temp_dir.h"

namespace slip::cli {
namespace {

void ExpectSameObject(const RobotModel& a, const RobotModel& b) {
  const ContactMaterial& ma = a.links[a.root].material;
  const ContactMaterial& mb = b.links[b.root].material;
  EXPECT_EQ(ma.lateral_friction, mb.lateral_friction);
  EXPECT_EQ(ma.spinning_friction, mb.spinning_friction);
  EXPECT_EQ(ma.rolling_friction, mb.rolling_friction);
  EXPECT_EQ(ma.restitution, mb.restitution);
  EXPECT_EQ(ma.contact_stiffness, mb.contact_stiffness);
  EXPECT_EQ(ma.contact_damping, mb.contact_damping);
  EXPECT_EQ(ma.patch_length, mb.patch_length);
  EXPECT_EQ(ma.patch_width, mb.patch_width);
  EXPECT_EQ(ma.deformable, mb.deformable);
  ASSERT_TRUE(a.object && b.object);
  EXPECT_EQ(a.object->surface_radius, b.object->surface_radius);
  EXPECT_EQ(a.object->deformable, b.object->deformable);
  EXPECT_EQ(a.object->grasp_frame, b.object->grasp_frame);
  const Eigen::Isometry3d Xa = a.LinkPoseInRoot(a.FindLink(a.object->grasp_frame));
  const Eigen::Isometry3d Xb = b.LinkPoseInRoot(b.FindLink(b.object->grasp_frame));
  EXPECT_EQ(Xa.matrix(), Xb.matrix());
}

TEST(ObjectTemplateTest, TheWrittenSidecarReadsBackAsTheInferredObject) {
  testing::TempDir dir;
  // a cylinder lying along x (the grasp frame is turned) and a soft one
  const std::string turned =
      "<robot name=\"bottle\"><link name=\"body\">" + testing::Inertial(0.15, "0.001 0.002 0", 1.5e-5, 3e-4, 3e-4) +
      "<collision><origin xyz=\"0 0 0\" rpy=\"0 1.5707963267948966 0\"/><geometry><cylinder radius=\"0.0225\" "
      "length=\"0.17\"/></geometry></collision></link></robot>\n";
  for (const std::string material : {"plastic", "foam"}) {
    const std::string file = dir.Write(material + "/bottle.urdf", turned);
    ObjectDefaults d;
    d.material = material;
    d.grasp_offset = 0.0421;
    const auto inferred = LoadObjectUrdf(file, d);
    EXPECT_FALSE(InferredValues(*inferred).empty());
    const std::string text = ObjectSidecarText(*inferred);
    dir.Write(material + "/bottle.contact.yaml", text);
    const auto back = LoadObjectUrdf(file, ObjectDefaults{});  // other defaults: the sidecar gives everything
    EXPECT_TRUE(InferredValues(*back).empty()) << text;
    ExpectSameObject(*inferred, *back);
    EXPECT_NE(text.find("grasp_xyz_mm: [-41.1, 2, 0]"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace slip::cli

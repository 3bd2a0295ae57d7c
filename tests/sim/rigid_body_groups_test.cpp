// Welding links by fixed joints: combined mass, COM and inertia (parallel-axis theorem).

#include "engine/sim/rigid_body_groups.h"

#include <gtest/gtest.h>

#include "engine/sim/urdf_loader.h"
#include "tests/support/inline_urdf.h"

namespace slip {
namespace {

using testing::Inertial;

TEST(RigidBodyGroupsTest, FixedChildrenMergeIntoOneBodyWithParallelAxisInertia) {
  const std::string xml =
      "<robot name=\"r\"><link name=\"base\"/>"
      "<joint name=\"hinge\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/></joint>"
      "<link name=\"arm\">" + Inertial(1.0, "0 0 0", 0.01, 0.01, 0.01) + "</link>"
      "<joint name=\"weld\" type=\"fixed\"><parent link=\"arm\"/><child link=\"weight\"/><origin xyz=\"0.3 0 0\"/></joint>"
      "<link name=\"weight\">" + Inertial(2.0, "0 0 0", 0.002, 0.002, 0.002) + "</link>"
      "<joint name=\"tip\" type=\"fixed\"><parent link=\"weight\"/><child link=\"tip_frame\"/></joint>"
      "<link name=\"tip_frame\"/></robot>";
  const auto m = LoadUrdfString(xml, "r.urdf");
  const auto groups = GroupRigidBodies(*m);
  ASSERT_EQ(groups.size(), 2u);
  const BodyGroup& g = groups[1];
  EXPECT_EQ(g.links.size(), 3u);
  EXPECT_DOUBLE_EQ(g.mass, 3.0);
  EXPECT_NEAR(g.X_RC.translation().x(), 0.2, 1e-12);
  // about the combined COM: x axis only the own moments; y, z add m r^2 (r = 0.2 and 0.1)
  const Eigen::Matrix3d I = g.X_RC.linear() * g.principal_inertia.asDiagonal() * g.X_RC.linear().transpose();
  EXPECT_NEAR(I(0, 0), 0.012, 1e-12);
  EXPECT_NEAR(I(1, 1), 0.012 + 1.0 * 0.04 + 2.0 * 0.01, 1e-12);
  EXPECT_NEAR(I(2, 2), I(1, 1), 1e-12);
  const LinkInGroup tip = FindLinkInGroups(groups, m->FindLink("tip_frame"));
  EXPECT_EQ(tip.group, 1);
  EXPECT_NEAR(tip.X_RL.translation().x(), 0.3, 1e-12);
}

TEST(RigidBodyGroupsTest, OffDiagonalInertiaGetsRightHandedPrincipalAxes) {
  const std::string xml =
      "<robot name=\"o\"><link name=\"body\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"0.02\" iyy=\"0.03\" izz=\"0.04\" ixy=\"0.005\" ixz=\"0\" iyz=\"0.002\"/></inertial></link></robot>";
  const auto groups = GroupRigidBodies(*LoadUrdfString(xml, "o.urdf"));
  const BodyGroup& g = groups[0];
  EXPECT_NEAR(g.X_RC.linear().determinant(), 1.0, 1e-12);
  Eigen::Matrix3d expected;
  expected << 0.02, 0.005, 0, 0.005, 0.03, 0.002, 0, 0.002, 0.04;
  const Eigen::Matrix3d I = g.X_RC.linear() * g.principal_inertia.asDiagonal() * g.X_RC.linear().transpose();
  EXPECT_TRUE(I.isApprox(expected, 1e-12));
}

}  // namespace
}  // namespace slip

#include "engine/core/grasp_frame.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slip {
namespace {

Eigen::Isometry3d Pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// tool0 as the slip rig starts: approach along base +x, tool x pointing down
Eigen::Isometry3d StartTool() {
  Eigen::Matrix3d R;
  R << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  return Pose(R, {0.45, 0.11, 0.35});
}

// the pads' midpoint 0.15 m along the approach axis, grasp axis along tool -y, upright along tool -x
Eigen::Isometry3d GraspInTool() {
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitY();
  R.col(2) = -Eigen::Vector3d::UnitX();
  R.col(1) = R.col(2).cross(R.col(0));
  return Pose(R, {0.0, 0.0, 0.15});
}

TEST(GraspFrameTest, FromPadsMidpointGraspAxisAndUprightPerpendicular) {
  // pad 1 at -y looks along +y, pad 0 at +y looks along -y
  const Eigen::Isometry3d pad1 = Pose(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                      {0.01, -0.02, 0.1});
  const Eigen::Isometry3d pad0 = Pose(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                      {0.01, 0.02, 0.1});
  const Eigen::Isometry3d G = GraspFrameFromPads(pad0, pad1, Eigen::Vector3d(0.0, 0.3, 1.0));
  EXPECT_TRUE(G.translation().isApprox(Eigen::Vector3d(0.01, 0.0, 0.1), 1e-15));
  EXPECT_TRUE(G.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_TRUE(G.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  EXPECT_NEAR((G.linear().transpose() * G.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(G.linear().determinant(), 1.0, 1e-15);
}

TEST(GraspFrameTest, ToolRotationIsTheAngleAboutTheGraspAxisOnly) {
  const Eigen::Isometry3d start = StartTool(), G = GraspInTool();
  const Eigen::Vector3d axis_T = G.linear().col(0);
  for (double a : {-1.2, -0.1, 0.0, 0.3, 2.5}) {
    const Eigen::Matrix3d R = start.linear() * Eigen::AngleAxisd(a, axis_T).toRotationMatrix();
    EXPECT_NEAR(ToolRotationAboutGraspAxis(start.linear(), R, G), a, 1e-12) << a;
  }
  // a turn about an axis perpendicular to the grasp axis is no tool rotation
  const Eigen::Matrix3d tilt = start.linear() * Eigen::AngleAxisd(0.4, G.linear().col(1)).toRotationMatrix();
  EXPECT_NEAR(ToolRotationAboutGraspAxis(start.linear(), tilt, G), 0.0, 1e-12);
}

TEST(GraspFrameTest, TurnedToolKeepsThePadMidpointAndTurnsByTheAngle) {
  const Eigen::Isometry3d start = StartTool(), G = GraspInTool();
  EXPECT_TRUE(ToolPoseTurnedAboutGraspAxis(start, G, 0.0).isApprox(start, 1e-15));
  for (double a : {-0.5, 0.17, 1.0}) {
    const Eigen::Isometry3d X = ToolPoseTurnedAboutGraspAxis(start, G, a);
    EXPECT_TRUE((X * G).translation().isApprox((start * G).translation(), 1e-12)) << a;
    EXPECT_TRUE((X * G).linear().col(0).isApprox((start * G).linear().col(0), 1e-12)) << a;
    EXPECT_NEAR(ToolRotationAboutGraspAxis(start.linear(), X.linear(), G), a, 1e-12) << a;
    // the tool flange itself moves on a circle about the axis
    EXPECT_NEAR((X.translation() - (start * G).translation()).norm(), G.translation().norm(), 1e-12) << a;
  }
}

}  // namespace
}  // namespace slip

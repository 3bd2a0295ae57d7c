// The ground-truth angle: zero upright, sign, unwrapping past 180 deg; the label model's error.

#include "engine/sim/grasp_angle_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slip {
namespace {

Eigen::Isometry3d TurnedAbout(const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return X;
}

TEST(GraspAngleSensorTest, MeasuresTheTurnAboutTheGraspAxisAndUnwraps) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  GraspAngleSensor sensor;
  sensor.Reset(axis, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  EXPECT_NEAR(sensor.angle(), 0.0, 1e-12);
  double truth = 0.0;
  for (int i = 0; i < 400; ++i) {
    truth += 0.02;
    EXPECT_NEAR(sensor.Update(TurnedAbout(axis, truth)), truth, 1e-9);  // past 180 and 360 deg
  }
  // a turn about another axis (the object rolling along its own long axis) reads as no change
  GraspAngleSensor rolled;
  rolled.Reset(axis, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
  EXPECT_NEAR(rolled.Update(TurnedAbout(Eigen::Vector3d::UnitZ(), 0.7)), 0.0, 1e-12);
}

TEST(GraspAngleSensorTest, LabelModelIsSeededAndBounded) {
  AccelerometerLabelModel a, b, c;
  a.Reset(1);
  b.Reset(1);
  c.Reset(2);
  EXPECT_EQ(a.Label(1.0), b.Label(1.0));
  EXPECT_NE(a.CalibrationError(1.0), c.CalibrationError(1.0));
  for (double x = -0.35; x < 3.9; x += 0.01) EXPECT_LT(std::abs(a.CalibrationError(x)), 2.6 * M_PI / 180.0);
}

}  // namespace
}  // namespace slip

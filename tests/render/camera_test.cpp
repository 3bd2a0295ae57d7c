#include "engine/render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slip {
namespace {

OrbitCamera Camera() {
  OrbitCamera c;
  c.target = Eigen::Vector3d(0.2, -0.1, 0.3);
  c.yaw = 0.0;
  c.pitch = 0.0;
  c.distance = 2.0;
  c.fov_y = M_PI / 2;  // tan(fov/2) = 1
  return c;
}

TEST(OrbitCamera, EyeSitsAtDistanceAlongYawAndPitch) {
  OrbitCamera c = Camera();
  EXPECT_TRUE(c.Eye().isApprox(c.target + Eigen::Vector3d(2, 0, 0)));
  c.yaw = M_PI / 2;
  c.pitch = M_PI / 6;
  const Eigen::Vector3d expected = c.target + 2.0 * Eigen::Vector3d(0, std::cos(M_PI / 6), std::sin(M_PI / 6));
  EXPECT_NEAR((c.Eye() - expected).norm(), 0.0, 1e-12);
}

TEST(OrbitCamera, ViewMatrixIsRigidAndPutsTheEyeAtTheOrigin) {
  OrbitCamera c = Camera();
  c.yaw = 0.7;
  c.pitch = -0.4;
  const Eigen::Matrix4d V = c.ViewMatrix();
  const Eigen::Matrix3d R = V.block<3, 3>(0, 0);
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((V * c.Eye().homogeneous()).head<3>().norm(), 0.0, 1e-12);
  // the target lies straight ahead (-z) at the distance
  const Eigen::Vector4d t = V * c.target.homogeneous();
  EXPECT_NEAR(t.x(), 0.0, 1e-12);
  EXPECT_NEAR(t.y(), 0.0, 1e-12);
  EXPECT_NEAR(t.z(), -2.0, 1e-12);
}

TEST(OrbitCamera, ProjectsLikeAPinhole) {
  const OrbitCamera c = Camera();  // looking along -x from x = 2.2, fov 90 deg
  const int w = 640, h = 480;
  const auto centre = c.Project(c.target, w, h);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 320.0, 1e-9);
  EXPECT_NEAR(centre->y(), 240.0, 1e-9);
  EXPECT_NEAR(centre->z(), 2.0, 1e-9);
  // 0.5 m up at 2 m: y = h/2 - (0.5 / 2) / tan(45 deg) * h/2 = 180; +y world is to the right here
  const auto up = c.Project(c.target + Eigen::Vector3d(0, 0, 0.5), w, h);
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->y(), 180.0, 1e-9);
  EXPECT_NEAR(up->x(), 320.0, 1e-9);
  const auto right = c.Project(c.target + Eigen::Vector3d(0, 0.5, 0), w, h);
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x(), 320.0 + 0.25 * 240.0, 1e-9);  // square pixels: the same scale as y
  EXPECT_FALSE(c.Project(c.Eye() + Eigen::Vector3d(1, 0, 0), w, h));  // behind the eye
}

TEST(OrbitCamera, ProjectionMapsNearAndFarToTheClipRange) {
  const OrbitCamera c = Camera();
  const Eigen::Matrix4d P = c.ProjectionMatrix(1.5);
  for (double d : {c.near_plane, c.far_plane}) {
    const Eigen::Vector4d clip = P * Eigen::Vector4d(0, 0, -d, 1);
    EXPECT_NEAR(clip.z() / clip.w(), d == c.near_plane ? -1.0 : 1.0, 1e-9);
  }
}

TEST(OrbitCamera, OrbitKeepsDistanceAndClampsPitch) {
  OrbitCamera c = Camera();
  c.Orbit(100, 0);
  EXPECT_NEAR(c.yaw, -0.5, 1e-12);
  EXPECT_NEAR((c.Eye() - c.target).norm(), 2.0, 1e-12);
  c.Orbit(0, 1e6);
  EXPECT_LT(c.pitch, M_PI / 2);
  EXPECT_GT(c.pitch, M_PI / 2 - 0.02);
  c.Orbit(0, -1e7);
  EXPECT_GT(c.pitch, -M_PI / 2);
}

TEST(OrbitCamera, PanMovesTheSceneWithTheCursor) {
  OrbitCamera c = Camera();
  c.yaw = 0.3;
  c.pitch = 0.5;
  const Eigen::Vector3d point = c.target;
  c.Pan(40, -25, 480);
  const auto p = c.Project(point, 640, 480);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 320.0 + 40.0, 1e-6);
  EXPECT_NEAR(p->y(), 240.0 - 25.0, 1e-6);
}

TEST(OrbitCamera, ZoomScalesTheDistanceWithAFloor) {
  OrbitCamera c = Camera();
  c.Zoom(2);
  EXPECT_NEAR(c.distance, 2.0 * 0.81, 1e-12);
  c.Zoom(-1);
  EXPECT_NEAR(c.distance, 2.0 * 0.9, 1e-12);
  c.Zoom(1000);
  EXPECT_GT(c.distance, 0.0);
  EXPECT_NEAR(c.distance, 0.02, 1e-12);
}

}  // namespace
}  // namespace slip

#include "engine/render/camera.h"

#include <algorithm>
#include <cmath>

namespace slip {
namespace {
constexpr double kMaxPitch = M_PI / 2 - 0.01;
constexpr double kMinDistance = 0.02;  // [m]
}  // namespace

Eigen::Vector3d OrbitCamera::Eye() const {
  const Eigen::Vector3d dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  return target + distance * dir;
}

Eigen::Matrix4d OrbitCamera::ViewMatrix() const {
  // rows: right, up, back; z up in the world
  const Eigen::Vector3d eye = Eye();
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = f.dot(eye);
  return V;
}

Eigen::Matrix4d OrbitCamera::ProjectionMatrix(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fov_y);
  const double n = near_plane, f = far_plane;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (f + n) / (n - f);
  P(2, 3) = 2.0 * f * n / (n - f);
  P(3, 2) = -1.0;
  return P;
}

std::optional<Eigen::Vector3d> OrbitCamera::Project(const Eigen::Vector3d& p_W, int width, int height) const {
  const Eigen::Vector4d clip =
      ProjectionMatrix(static_cast<double>(width) / height) * ViewMatrix() * p_W.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector3d(0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height, clip.w());
}

void OrbitCamera::Orbit(double dx, double dy, double radians_per_pixel) {
  // drag right turns the scene right (the eye moves left); drag down looks from higher up
  yaw -= dx * radians_per_pixel;
  pitch = std::clamp(pitch + dy * radians_per_pixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::Pan(double dx, double dy, int viewport_height) {
  // metres per pixel in the plane through the target
  const double k = 2.0 * distance * std::tan(0.5 * fov_y) / std::max(1, viewport_height);
  const Eigen::Matrix4d V = ViewMatrix();
  const Eigen::Vector3d right = V.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3d up = V.block<1, 3>(1, 0).transpose();
  target += k * (-dx * right + dy * up);
}

void OrbitCamera::Zoom(double wheel_steps, double factor_per_step) {
  distance = std::max(kMinDistance, distance * std::pow(factor_per_step, wheel_steps));
}

}  // namespace slip

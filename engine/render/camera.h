#pragma once
// An orbit camera (target, yaw, pitch, distance) with OpenGL-convention matrices, the mouse
// gestures of a simulator viewer (orbit, pan, zoom) and world -> pixel projection. Z is up.

#include <Eigen/Geometry>
#include <optional>

namespace slip {

struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // the point looked at and orbited [m]
  double yaw = 0.0;        // azimuth of the eye about +z, measured from +x [rad]
  double pitch = 0.3;      // elevation of the eye above the target's horizontal plane [rad], |pitch| < pi/2
  double distance = 1.0;   // eye to target [m], > 0
  double fov_y = 0.7;      // vertical field of view [rad]
  double near_plane = 0.01;  // [m]
  double far_plane = 50.0;   // [m]

  Eigen::Vector3d Eye() const;                             // camera position [m]
  Eigen::Matrix4d ViewMatrix() const;                      // world -> camera (right-handed, -z forward, +y up)
  Eigen::Matrix4d ProjectionMatrix(double aspect) const;   // perspective, clip z in [-w, w]

  /// Pixel (x right, y down, origin at the top-left corner, pixel centres at +0.5) and depth
  /// (distance along the view axis [m]) of a world point; nullopt behind the camera.
  std::optional<Eigen::Vector3d> Project(const Eigen::Vector3d& p_W, int width, int height) const;

  /// Mouse gestures; dx, dy in pixels (y down), as a drag of the left / right button or the wheel.
  void Orbit(double dx, double dy, double radians_per_pixel = 0.005);
  void Pan(double dx, double dy, int viewport_height);     // the scene follows the cursor
  void Zoom(double wheel_steps, double factor_per_step = 0.9);  // > 0 moves in
};

}  // namespace slip

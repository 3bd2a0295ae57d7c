#include "engine/sim/grasp_angle_sensor.h"

#include <cmath>

namespace slip {

void GraspAngleSensor::Reset(const Eigen::Vector3d& axis_G, const Eigen::Vector3d& up_G,
                             const Eigen::Vector3d& long_axis_O, const Eigen::Isometry3d& X_GO) {
  axis_G_ = axis_G.normalized();
  up_G_ = (up_G - up_G.dot(axis_G_) * axis_G_).normalized();
  long_axis_O_ = long_axis_O.normalized();
  last_raw_ = Raw(X_GO);
  angle_ = last_raw_;
}

double GraspAngleSensor::Raw(const Eigen::Isometry3d& X_GO) const {
  // the object's long axis, projected on the plane normal to the grasp axis
  const Eigen::Vector3d a = X_GO.linear() * long_axis_O_;
  const Eigen::Vector3d left = axis_G_.cross(up_G_);  // +90 deg
  return std::atan2(a.dot(left), a.dot(up_G_));
}

double GraspAngleSensor::Update(const Eigen::Isometry3d& X_GO) {
  const double raw = Raw(X_GO);
  double delta = raw - last_raw_;
  delta -= 2.0 * M_PI * std::round(delta / (2.0 * M_PI));
  angle_ += delta;
  last_raw_ = raw;
  return angle_;
}

void AccelerometerLabelModel::Reset(uint64_t seed) {
  rng_.seed(seed);
  std::uniform_real_distribution<double> u(0.0, 2.0 * M_PI);
  phase1_ = u(rng_);
  phase2_ = u(rng_);
  std::uniform_real_distribution<double> where(0.0, 200.0);
  bump_centre_ = where(rng_) * M_PI / 180.0;
}

double AccelerometerLabelModel::CalibrationError(double true_angle) const {
  const double deg = M_PI / 180.0;
  const double x = (true_angle - bump_centre_) / (config_.bump_width_deg * deg);
  return deg * (config_.smooth_amplitude_deg * (std::sin(true_angle + phase1_) + 0.5 * std::sin(3.0 * true_angle + phase2_)) +
                config_.bump_amplitude_deg * std::exp(-x * x));
}

double AccelerometerLabelModel::Label(double true_angle) {
  std::normal_distribution<double> noise(0.0, config_.noise_deg * M_PI / 180.0);
  return true_angle + CalibrationError(true_angle) + noise(rng_);
}

}  // namespace slip

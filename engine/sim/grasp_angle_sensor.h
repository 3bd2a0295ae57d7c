#pragma once
// Ground truth of the in-hand angle (for recorders and metrics only, never for controllers):
// the object's rotation about the grasp axis relative to the gripper, 0 = upright (twelve
// o'clock), counter-clockwise positive seen from pad 0 looking toward pad 1 (right-handed about
// the grasp axis from pad 1 to pad 0), unwrapped (continuous past +-180 deg).
// Also a label model emulating the paper's calibrated accelerometer (GP over -20..220 deg: mean
// error 0.4 deg, max 2.1 deg).

#include <Eigen/Geometry>
#include <cstdint>
#include <random>

namespace slip {

class GraspAngleSensor {
 public:
  /// `X_GO0`: object frame in the gripper frame at the start; `up_G`: the gripper-frame
  /// direction of "upright" (world up at the start); `axis_G`: the grasp axis (unit, pad 1 -> 0).
  void Reset(const Eigen::Vector3d& axis_G, const Eigen::Vector3d& up_G, const Eigen::Vector3d& long_axis_O,
             const Eigen::Isometry3d& X_GO);
  /// Updates from the object pose in the gripper frame; returns the unwrapped angle [rad].
  double Update(const Eigen::Isometry3d& X_GO);
  double angle() const { return angle_; }

 private:
  double Raw(const Eigen::Isometry3d& X_GO) const;
  Eigen::Vector3d axis_G_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up_G_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d long_axis_O_ = Eigen::Vector3d::UnitZ();
  double angle_ = 0.0;
  double last_raw_ = 0.0;
};

/// The accelerometer label: truth + a smooth, seeded calibration error + white noise.
struct AccelerometerLabelConfig {
  double smooth_amplitude_deg = 0.35;  // slow error over the angle
  double bump_amplitude_deg = 1.9;     // one local miscalibration (where the GP had few points)
  double bump_width_deg = 6.0;
  double noise_deg = 0.08;             // per sample
};

class AccelerometerLabelModel {
 public:
  explicit AccelerometerLabelModel(const AccelerometerLabelConfig& config = {}) : config_(config) {}
  void Reset(uint64_t seed);
  /// The label [rad] for a true angle [rad].
  double Label(double true_angle);
  /// The deterministic part of the error [rad] (no white noise).
  double CalibrationError(double true_angle) const;

 private:
  AccelerometerLabelConfig config_;
  std::mt19937_64 rng_;
  double phase1_ = 0.0, phase2_ = 0.0, bump_centre_ = 0.0;
};

}  // namespace slip

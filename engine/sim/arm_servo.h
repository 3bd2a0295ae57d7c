#pragma once
// The UR control box's joint servo: commands are taken once per control cycle (8 ms on CB3,
// 2 ms on e-Series); between cycles the reference moves toward the command within the joint
// speed and acceleration limits. The world's joint motors then track this reference with the
// joints' torque limits, so the arm stays a dynamic body. No Bullet here.

#include <cstddef>
#include <vector>

namespace slip {

struct ArmServoConfig {
  double control_period = 0.008;       // [s] 125 Hz (CB3); 0.002 for e-Series
  double acceleration_limit = 14.0;    // per joint [rad/s^2] (about 800 deg/s^2)
  std::vector<double> velocity_limits; // per joint [rad/s]; from the URDF (UR5: pi)
  std::vector<double> effort_limits;   // per joint [N m]; from the URDF (150 / 28)
};

enum class ArmCommandMode { kPosition, kVelocity };

class ArmServo {
 public:
  explicit ArmServo(const ArmServoConfig& config);
  /// Starts at rest at q.
  void Reset(const std::vector<double>& q);
  /// servoj-like: move to q [rad]; latched at the next control cycle.
  void CommandPosition(const std::vector<double>& q);
  /// speedj-like: joint velocities [rad/s]; latched at the next control cycle.
  void CommandVelocity(const std::vector<double>& qd);
  /// Advances the reference by dt [s] (the physics step).
  void Advance(double dt);

  const std::vector<double>& reference_position() const { return q_ref_; }
  const std::vector<double>& reference_velocity() const { return qd_ref_; }
  const ArmServoConfig& config() const { return config_; }
  std::size_t size() const { return q_ref_.size(); }

 private:
  ArmServoConfig config_;
  std::vector<double> q_ref_, qd_ref_;
  std::vector<double> pending_, active_;
  ArmCommandMode pending_mode_ = ArmCommandMode::kPosition;
  ArmCommandMode active_mode_ = ArmCommandMode::kPosition;
  bool has_pending_ = false;
  double time_to_next_cycle_ = 0.0;    // [s]
};

}  // namespace slip

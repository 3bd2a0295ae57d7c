#include "engine/sim/arm_servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slip {

ArmServo::ArmServo(const ArmServoConfig& config) : config_(config) {
  if (!(config_.control_period > 0.0)) throw std::invalid_argument("ArmServo: control_period must be > 0");
  if (config_.velocity_limits.size() != config_.effort_limits.size())
    throw std::invalid_argument("ArmServo: one velocity and one effort limit per joint");
  Reset(std::vector<double>(config_.velocity_limits.size(), 0.0));
}

void ArmServo::Reset(const std::vector<double>& q) {
  if (q.size() != config_.velocity_limits.size()) throw std::invalid_argument("ArmServo::Reset: wrong joint count");
  q_ref_ = q;
  qd_ref_.assign(q.size(), 0.0);
  active_ = q;
  pending_ = q;  // sized now, so a later command copies without allocating
  active_mode_ = ArmCommandMode::kPosition;
  has_pending_ = false;
  time_to_next_cycle_ = 0.0;
}

void ArmServo::CommandPosition(const std::vector<double>& q) {
  if (q.size() != q_ref_.size()) throw std::invalid_argument("ArmServo::CommandPosition: wrong joint count");
  pending_ = q;
  pending_mode_ = ArmCommandMode::kPosition;
  has_pending_ = true;
}

void ArmServo::CommandVelocity(const std::vector<double>& qd) {
  if (qd.size() != q_ref_.size()) throw std::invalid_argument("ArmServo::CommandVelocity: wrong joint count");
  pending_ = qd;
  pending_mode_ = ArmCommandMode::kVelocity;
  has_pending_ = true;
}

void ArmServo::Advance(double dt) {
  // latch a new command at each control cycle boundary
  time_to_next_cycle_ -= dt;
  if (time_to_next_cycle_ <= 1e-12) {
    time_to_next_cycle_ += config_.control_period;
    if (has_pending_) {
      active_ = pending_;
      active_mode_ = pending_mode_;
      has_pending_ = false;
    }
  }
  // per joint: desired velocity (stop-distance profile for positions), then acceleration limit
  const double a = config_.acceleration_limit;
  for (size_t i = 0; i < q_ref_.size(); ++i) {
    const double v_max = config_.velocity_limits[i] > 0.0 ? config_.velocity_limits[i] : 1e9;
    double v_des = 0.0;
    if (active_mode_ == ArmCommandMode::kPosition) {
      const double e = active_[i] - q_ref_[i];
      // braking profile with one step of look-ahead so the reference lands on the target
      const double v_brake = std::sqrt(2.0 * a * std::abs(e));
      v_des = std::copysign(std::min({v_max, v_brake, std::abs(e) / dt}), e);
    } else {
      v_des = std::clamp(active_[i], -v_max, v_max);
    }
    const double dv = std::clamp(v_des - qd_ref_[i], -a * dt, a * dt);
    qd_ref_[i] += dv;
    q_ref_[i] += qd_ref_[i] * dt;
  }
}

}  // namespace slip

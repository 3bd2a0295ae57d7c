#include "engine/sim/robotiq_gripper_model.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace slip {
namespace {

// commands due within this of a step's start time take effect in that step [s]
constexpr double kDueSlack = 1e-9;

void Check(bool ok, const ErrorSite& site, const std::string& field, const std::string& problem) {
  if (ok) return;
  ErrorSite s = site;
  if (s.element.empty()) {
    s.element = "gripper";
    s.name = "robotiq_2f85";
  }
  ThrowConfigError(s, field + " " + problem, "see RobotiqGripperConfig for ranges and units");
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

void ValidateRobotiqGripperConfig(const RobotiqGripperConfig& c, const ErrorSite& site) {
  Check(Finite(c.stroke) && c.stroke > 0.0, site, "stroke", "must be > 0 [m]");
  Check(Finite(c.encoder_open) && c.encoder_open >= 0.0 && c.encoder_open <= 255.0, site, "encoder_open",
        "must be within 0..255");
  Check(Finite(c.encoder_closed) && c.encoder_closed > c.encoder_open && c.encoder_closed <= 255.0, site,
        "encoder_closed", "must be within encoder_open..255 and above encoder_open");
  Check(Finite(c.min_speed) && c.min_speed > 0.0, site, "min_speed", "must be > 0 [m/s]");
  Check(Finite(c.max_speed) && c.max_speed >= c.min_speed, site, "max_speed", "must be >= min_speed [m/s]");
  Check(Finite(c.min_force) && c.min_force >= 0.0, site, "min_force", "must be >= 0 [N]");
  Check(Finite(c.max_force) && c.max_force >= c.min_force, site, "max_force", "must be >= min_force [N]");
  Check(Finite(c.latency) && c.latency >= 0.0, site, "latency", "must be >= 0 [s]");
  Check(Finite(c.position_tolerance) && c.position_tolerance >= 0.0, site, "position_tolerance",
        "must be >= 0 [m]");
  Check(Finite(c.detect_force_fraction) && c.detect_force_fraction > 0.0 && c.detect_force_fraction <= 1.0,
        site, "detect_force_fraction", "must be within (0, 1]");
  Check(Finite(c.stall_speed) && c.stall_speed >= 0.0, site, "stall_speed", "must be >= 0 [m/s]");
  Check(Finite(c.detect_time) && c.detect_time >= 0.0, site, "detect_time", "must be >= 0 [s]");
  Check(Finite(c.object_lost_distance) && c.object_lost_distance >= 0.0, site, "object_lost_distance",
        "must be >= 0 [m]");
}

double RobotiqOpeningForRegister(const RobotiqGripperConfig& c, double position) {
  return c.stroke * (c.encoder_closed - position) / (c.encoder_closed - c.encoder_open);
}

double RobotiqRegisterForOpening(const RobotiqGripperConfig& c, double opening) {
  return c.encoder_closed - opening * (c.encoder_closed - c.encoder_open) / c.stroke;
}

double RobotiqTargetOpening(const RobotiqGripperConfig& c, std::uint8_t position) {
  return std::min(c.stroke, RobotiqOpeningForRegister(c, position));
}

std::uint8_t RobotiqPositionForOpening(const RobotiqGripperConfig& c, double opening) {
  const double r = RobotiqRegisterForOpening(c, opening);
  if (!(r > 0.0)) return 0;  // also NaN
  if (r >= 255.0) return 255;
  return static_cast<std::uint8_t>(std::lround(r));
}

double RobotiqOpeningPerUnit(const RobotiqGripperConfig& c) {
  return c.stroke / (c.encoder_closed - c.encoder_open);
}

double RobotiqSpeedForRegister(const RobotiqGripperConfig& c, std::uint8_t speed) {
  return c.min_speed + (c.max_speed - c.min_speed) * speed / 255.0;
}

double RobotiqForceForRegister(const RobotiqGripperConfig& c, std::uint8_t force) {
  return c.min_force + (c.max_force - c.min_force) * force / 255.0;
}

RobotiqGripperModel::RobotiqGripperModel(const RobotiqGripperConfig& config) : config_(config) {
  ValidateRobotiqGripperConfig(config_);
  Reset();
}

void RobotiqGripperModel::Reset() { Reset(config_.stroke); }

void RobotiqGripperModel::Reset(double opening) {
  const double x = Finite(opening) ? std::clamp(opening, 0.0, config_.stroke) : config_.stroke;
  pending_head_ = 0;
  pending_count_ = 0;
  target_ = x;
  speed_ = config_.min_speed;
  force_limit_ = config_.min_force;
  force_mode_ = false;
  reference_ = x;
  previous_measured_ = x;
  has_previous_ = false;
  stall_timer_ = 0.0;
  object_latched_ = false;
  stop_opening_ = x;
  status_ = RobotiqGripperStatus{};
  status_.g_pr = RobotiqPositionForOpening(config_, x);
  status_.g_po = status_.g_pr;
  drive_ = GripperDrive{reference_, force_limit_};
}

bool RobotiqGripperModel::Command(std::uint8_t position, std::uint8_t speed, std::uint8_t force,
                                  double t) noexcept {
  if (!Finite(t) || pending_count_ == kMaxPending) return false;
  // keep the delay line ordered: a write never overtakes an earlier one
  double due = t + config_.latency;
  if (pending_count_ > 0) {
    const PendingCommand& last = pending_[(pending_head_ + pending_count_ - 1) % kMaxPending];
    due = std::max(due, last.due);
  }
  pending_[(pending_head_ + pending_count_) % kMaxPending] = PendingCommand{due, position, speed, force};
  ++pending_count_;
  return true;
}

void RobotiqGripperModel::CommandForce(double newtons_per_finger) noexcept {
  pending_head_ = 0;
  pending_count_ = 0;
  force_mode_ = true;
  target_ = RobotiqOpeningForRegister(config_, 255.0);
  reference_ = target_;
  force_limit_ = newtons_per_finger > 0.0 ? newtons_per_finger : 0.0;  // NaN -> 0
  status_.g_gto = 1;
  status_.g_pr = 255;
  object_latched_ = false;
  stall_timer_ = 0.0;
}

void RobotiqGripperModel::Latch(const PendingCommand& cmd, double measured_opening) noexcept {
  force_mode_ = false;
  target_ = RobotiqTargetOpening(config_, cmd.position);
  speed_ = RobotiqSpeedForRegister(config_, cmd.speed);
  force_limit_ = RobotiqForceForRegister(config_, cmd.force);
  status_.g_gto = 1;
  status_.g_pr = cmd.position;
  object_latched_ = false;
  stall_timer_ = 0.0;
  // release wind-up: a reference that ran past the fingers restarts from where they are
  if (Finite(measured_opening)) {
    if (target_ > reference_ && reference_ < measured_opening) reference_ = std::min(measured_opening, target_);
    if (target_ < reference_ && reference_ > measured_opening) reference_ = std::max(measured_opening, target_);
  }
}

GripperDrive RobotiqGripperModel::Step(double t, double dt, double measured_opening,
                                       double measured_force) noexcept {
  // apply the writes that are due
  while (pending_count_ > 0 && pending_[pending_head_].due <= t + kDueSlack) {
    Latch(pending_[pending_head_], measured_opening);
    pending_head_ = (pending_head_ + 1) % kMaxPending;
    --pending_count_;
  }

  // move the reference toward the target at the commanded rate (force mode: at the target)
  if (force_mode_) {
    reference_ = target_;
  } else if (dt > 0.0) {
    const double max_step = speed_ * dt;
    const double error = target_ - reference_;
    reference_ = std::abs(error) <= max_step ? target_ : reference_ + std::copysign(max_step, error);
  }

  // status registers
  if (Finite(measured_opening)) status_.g_po = RobotiqPositionForOpening(config_, measured_opening);
  UpdateObjectStatus(dt, measured_opening, measured_force);

  drive_ = GripperDrive{reference_, force_limit_};
  return drive_;
}

void RobotiqGripperModel::UpdateObjectStatus(double dt, double measured, double force) noexcept {
  if (!Finite(measured) || !Finite(force)) return;
  // opening rate from the previous measurement
  double rate = 0.0;
  if (has_previous_ && dt > 0.0) rate = (measured - previous_measured_) / dt;
  if (dt > 0.0 || !has_previous_) {
    previous_measured_ = measured;
    has_previous_ = true;
  }

  if (status_.g_gto == 0) {
    status_.g_obj = static_cast<std::uint8_t>(GripperObjectStatus::kMoving);
    return;
  }

  // a latched detection holds until the fingers move on past the stop point toward the target
  if (object_latched_) {
    const bool closing = status_.g_obj == static_cast<std::uint8_t>(GripperObjectStatus::kStoppedClosing);
    const bool lost = closing ? measured < stop_opening_ - config_.object_lost_distance
                              : measured > stop_opening_ + config_.object_lost_distance;
    if (!lost) return;
    object_latched_ = false;
    stall_timer_ = 0.0;
  }

  // the reachable target: requests past the touching point end at 0
  const double goal = std::clamp(target_, 0.0, config_.stroke);
  const double tol = config_.position_tolerance;
  const bool pushing = force >= config_.detect_force_fraction * force_limit_ && force > 0.0;
  const bool stopped = std::abs(rate) <= config_.stall_speed;
  // blocked: short of the goal while the drive pushes the fingers toward it
  const bool blocked_closing = measured > goal + tol && reference_ < measured;
  const bool blocked_opening = measured < goal - tol && reference_ > measured;

  if (pushing && stopped && (blocked_closing || blocked_opening)) {
    if (dt > 0.0) stall_timer_ += dt;
    if (stall_timer_ >= config_.detect_time) {
      object_latched_ = true;
      stop_opening_ = measured;
      status_.g_obj = static_cast<std::uint8_t>(blocked_closing ? GripperObjectStatus::kStoppedClosing
                                                                : GripperObjectStatus::kStoppedOpening);
      return;
    }
  } else {
    stall_timer_ = 0.0;
  }

  const bool arrived = reference_ == target_ && std::abs(measured - goal) <= tol;
  status_.g_obj = static_cast<std::uint8_t>(arrived ? GripperObjectStatus::kAtRequested
                                                    : GripperObjectStatus::kMoving);
}

bool RobotiqGripperModel::ObjectDetected() const {
  return status_.g_obj == static_cast<std::uint8_t>(GripperObjectStatus::kStoppedOpening) ||
         status_.g_obj == static_cast<std::uint8_t>(GripperObjectStatus::kStoppedClosing);
}

}  // namespace slip

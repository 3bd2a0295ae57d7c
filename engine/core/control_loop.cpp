#include "engine/core/control_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>

#include "engine/core/config_error.h"

namespace slip {

double SteadyClockSeconds() noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ControlLoop::ControlLoop(RobotInterface& robot, const ControlLoopConfig& config)
    : robot_(robot), config_(config), description_(robot.Describe()), filter_(description_) {
  if (config_.stale_ticks < 1)
    throw ConfigError("control loop: stale_ticks must be at least 1 (got " + std::to_string(config_.stale_ticks) + ")");
  if (!(description_.tick_rate_hz > 0.0))
    throw ConfigError("control loop: the robot describes no tick rate (" + std::to_string(description_.tick_rate_hz) +
                      " Hz)");
  period_ = 1.0 / description_.tick_rate_hz;
  // k frame periods when frames come slower than ticks
  const double ticks_per_frame =
      description_.tactile_rate_hz > 0.0 ? description_.tick_rate_hz / description_.tactile_rate_hz : 1.0;
  tactile_limit_ = config_.stale_ticks * std::max(1, static_cast<int>(std::ceil(ticks_per_frame - 1e-9)));
  step_seconds_.reserve(std::max<std::size_t>(config_.latency_capacity, 1));
}

void ControlLoop::CheckRate(const Controller& controller) const {
  const ControllerInfo info = controller.Info();
  if (std::abs(info.rate_hz - description_.tick_rate_hz) > 1e-9 * description_.tick_rate_hz)
    throw ConfigError("controller '" + info.name + "' runs at " + std::to_string(info.rate_hz) +
                      " Hz but the robot ticks at " + std::to_string(description_.tick_rate_hz) +
                      " Hz: set the scene's control rate to the controller's");
}

IoStatus ControlLoop::Start(Controller& controller) {
  CheckRate(controller);
  filter_ = SafetyFilter(description_);
  controller_ = nullptr;
  ticks_ = 0;
  step_seconds_.clear();
  deadlines_ = DeadlineStats{};
  status_ = IoStatus::kOk;
  reason_[0] = '\0';
  started_ = false;
  const IoStatus status = AfterRead(robot_.Read(obs_));
  if (status != IoStatus::kOk) return status;
  controller.Reset(description_, obs_);
  controller_ = &controller;
  return status;
}

void ControlLoop::SwapController(Controller& controller) {
  CheckRate(controller);
  controller.Reset(description_, obs_);
  controller_ = &controller;
}

IoStatus ControlLoop::Tick() noexcept {
  if (status_ != IoStatus::kOk) return status_;
  if (!controller_) return Fail(false, "control loop: Tick before a successful Start");
  // step, timed (wall clock), then filter and write; the next read waits for the next tick
  const double t0 = config_.clock();
  const Command raw = controller_->Step(obs_);
  const double seconds = config_.clock() - t0;
  if (step_seconds_.size() < step_seconds_.capacity()) {
    step_seconds_.push_back(seconds);
  } else {
    step_seconds_[static_cast<std::size_t>(ticks_) % step_seconds_.size()] = seconds;
  }
  if (seconds > period_) ++deadlines_.step_overruns;
  ++ticks_;
  command_ = filter_.Apply(raw, obs_);
  const IoStatus written = robot_.Write(command_);
  if (config_.clock() - t0 > period_) ++deadlines_.tick_overruns;
  if (written == IoStatus::kFailed) return Fail(false, "%s", robot_.failure_reason());
  if (written == IoStatus::kFinished) return status_ = IoStatus::kFinished;
  return AfterRead(robot_.Read(obs_));
}

IoStatus ControlLoop::AfterRead(IoStatus read) noexcept {
  const double now = config_.clock();
  if (started_ && robot_.real_time() && now - last_read_wall_ > period_ * (1.0 + config_.read_tolerance))
    ++deadlines_.late_reads;
  last_read_wall_ = now;
  if (read == IoStatus::kFailed) return Fail(false, "%s", robot_.failure_reason());
  // faults end the episode in the tick that reads them
  if (obs_.protective_stop) return Fail(true, "protective stop of the arm at t = %.3f s", obs_.time);
  if (obs_.gripper.g_flt != 0)
    return Fail(true, "gripper fault gFLT = 0x%02X at t = %.3f s", static_cast<unsigned>(obs_.gripper.g_flt), obs_.time);
  // staleness: the robot's clock must advance and tactile frames must keep coming
  if (started_ && !(obs_.time > last_state_time_)) {
    ++stale_state_;
  } else {
    stale_state_ = 0;
    last_state_time_ = obs_.time;
  }
  stale_tactile_ = obs_.tactile_fresh ? 0 : stale_tactile_ + 1;
  started_ = true;
  if (stale_state_ >= config_.stale_ticks)
    return Fail(true, "stale robot state: the robot's time stayed at %.3f s for %d reads", last_state_time_,
                stale_state_);
  if (stale_tactile_ >= tactile_limit_)
    return Fail(true, "stale tactile data: no new frame for %d reads (robot time %.3f s)", stale_tactile_, obs_.time);
  if (read == IoStatus::kFinished) status_ = IoStatus::kFinished;
  return status_;
}

IoStatus ControlLoop::Fail(bool send_safe_command, const char* format, ...) noexcept {
  va_list args;
  va_start(args, format);
  std::vsnprintf(reason_, sizeof reason_, format, args);
  va_end(args);
  if (reason_[0] == '\0') std::snprintf(reason_, sizeof reason_, "the robot failed without saying why");
  status_ = IoStatus::kFailed;
  if (send_safe_command) {
    command_ = SafeCommand();
    if (robot_.Write(command_) == IoStatus::kFailed) {
      const std::size_t used = std::strlen(reason_);
      std::snprintf(reason_ + used, sizeof reason_ - used, "; the safe command failed too: %s", robot_.failure_reason());
    }
  }
  return status_;
}

LatencySummary ControlLoop::StepLatency() const {
  LatencySummary s;
  s.samples = static_cast<std::int64_t>(step_seconds_.size());
  if (step_seconds_.empty()) return s;
  std::vector<double> sorted = step_seconds_;
  std::sort(sorted.begin(), sorted.end());
  auto at = [&](double q) {
    return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * static_cast<double>(sorted.size())))];
  };
  s.p50 = at(0.50);
  s.p99 = at(0.99);
  s.max = sorted.back();
  return s;
}

}  // namespace slip

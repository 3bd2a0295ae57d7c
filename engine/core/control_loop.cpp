#include "engine/core/control_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "engine/core/config_error.h"

namespace slip {

ControlLoop::ControlLoop(RobotInterface& robot, std::size_t latency_capacity)
    : robot_(robot), description_(robot.Describe()), filter_(description_) {
  step_seconds_.reserve(std::max<std::size_t>(latency_capacity, 1));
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
  const IoStatus status = robot_.Read(obs_);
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
  if (!controller_) return IoStatus::kFailed;
  // step, timed (wall clock), then filter and write; the next read waits for the next tick
  const auto t0 = std::chrono::steady_clock::now();
  const Command raw = controller_->Step(obs_);
  const auto t1 = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(t1 - t0).count();
  if (step_seconds_.size() < step_seconds_.capacity()) {
    step_seconds_.push_back(seconds);
  } else {
    step_seconds_[static_cast<std::size_t>(ticks_) % step_seconds_.size()] = seconds;
  }
  ++ticks_;
  command_ = filter_.Apply(raw);
  const IoStatus written = robot_.Write(command_);
  if (written != IoStatus::kOk) return written;
  return robot_.Read(obs_);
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

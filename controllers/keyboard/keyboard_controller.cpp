#include "controllers/keyboard/keyboard_controller.h"

#include <algorithm>
#include <memory>

namespace slip {

KeyboardController::KeyboardController(const KeyboardConfig& config) : config_(config) {}

ControllerInfo KeyboardController::Info() const { return {"keyboard", config_.rate_hz, false}; }

void KeyboardController::Reset(const RobotDescription&, const Observation& first) {
  head_.store(tail_.load(std::memory_order_acquire), std::memory_order_release);
  position_ = first.gripper.g_pr;
  rotation_ = first.tool_rotation;
  telemetry_ = ControllerTelemetry{};
  telemetry_.phase = ControllerPhase::kManual;
}

bool KeyboardController::Push(KeyboardEvent event) {
  const std::lock_guard<std::mutex> lock(push_mutex_);
  const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
  if (tail - head_.load(std::memory_order_acquire) >= kQueueCapacity) return false;
  queue_[tail % kQueueCapacity] = event;
  tail_.store(tail + 1, std::memory_order_release);
  return true;
}

int KeyboardController::pending() const {
  return static_cast<int>(tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire));
}

Command KeyboardController::Step(const Observation& obs) noexcept {
  // apply every queued event in order; the last gripper and arm requests win
  Command c;
  bool gripper = false, arm = false;
  std::uint8_t speed = config_.speed, force = config_.force;
  const std::uint32_t tail = tail_.load(std::memory_order_acquire);
  std::uint32_t head = head_.load(std::memory_order_relaxed);
  for (; head != tail; ++head) {
    switch (queue_[head % kQueueCapacity]) {
      case KeyboardEvent::kOpenUnit:
      case KeyboardEvent::kCloseUnit: {
        // when the latest request stopped on the object, move from where the fingers are (gPO)
        const bool stopped = obs.gripper.g_obj == static_cast<std::uint8_t>(GripperObjectStatus::kStoppedClosing) ||
                             obs.gripper.g_obj == static_cast<std::uint8_t>(GripperObjectStatus::kStoppedOpening);
        const int from = stopped && !gripper && obs.gripper.g_pr == position_ ? obs.gripper.g_po : position_;
        const bool open = queue_[head % kQueueCapacity] == KeyboardEvent::kOpenUnit;
        position_ = std::clamp(from + (open ? -1 : 1), 0, 255);
        speed = config_.speed;
        force = config_.force;
        gripper = true;
        break;
      }
      case KeyboardEvent::kCloseFully:
        position_ = 255;
        speed = 255;
        force = 255;
        gripper = true;
        break;
      case KeyboardEvent::kTurnPlus:
        rotation_ = std::min(rotation_ + config_.turn_step, M_PI);
        arm = true;
        break;
      case KeyboardEvent::kTurnMinus:
        rotation_ = std::max(rotation_ - config_.turn_step, -M_PI);
        arm = true;
        break;
      case KeyboardEvent::kSlope:
        rotation_ = config_.slope;
        arm = true;
        break;
    }
  }
  head_.store(head, std::memory_order_release);
  if (gripper) {
    c.gripper_write = true;
    c.gripper_position = static_cast<std::uint8_t>(position_);
    c.gripper_speed = speed;
    c.gripper_force = force;
  }
  if (arm) {
    c.arm_mode = ArmMode::kToolRotation;
    c.tool_rotation = rotation_;
  }
  return c;
}

std::unique_ptr<Controller> MakeKeyboardController(const ControllerParams& params) {
  KeyboardConfig c;
  c.rate_hz = params.Number("rate_hz", c.rate_hz, 1.0, 10000.0);
  c.turn_step = params.Number("turn_step_deg", c.turn_step * 180.0 / M_PI, 0.0, 90.0) * M_PI / 180.0;
  c.slope = params.Number("slope_deg", c.slope * 180.0 / M_PI, 0.0, 90.0) * M_PI / 180.0;
  c.speed = static_cast<std::uint8_t>(params.Integer("speed", c.speed, 0, 255));
  c.force = static_cast<std::uint8_t>(params.Integer("force", c.force, 0, 255));
  return std::make_unique<KeyboardController>(c);
}

}  // namespace slip

#include "tests/support/scripted_robot.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace slip::testing_support {

RobotDescription ScriptedRobotDescription(double tick_rate_hz) {
  RobotDescription d;
  d.tick_rate_hz = tick_rate_hz;
  for (int j = 0; j < kArmJoints; ++j) {
    const double limit = j == 2 ? M_PI : 2.0 * M_PI;
    d.joint_lower[j] = -limit;
    d.joint_upper[j] = limit;
  }
  return d;
}

std::vector<Observation> MakeScript(int ticks, double tick_rate_hz,
                                    const std::function<void(int, Observation&)>& edit) {
  std::vector<Observation> script(static_cast<std::size_t>(std::max(ticks, 0)));
  for (int i = 0; i < ticks; ++i) {
    Observation& o = script[static_cast<std::size_t>(i)];
    o.time = i / tick_rate_hz;
    o.tactile.time = o.time;
    o.tactile.s.fill(1000);
    o.tactile_fresh = true;
    o.tactile_baseline.s.fill(1000);
    if (edit) edit(i, o);
  }
  return script;
}

ScriptedRobot::ScriptedRobot(std::vector<Observation> script, RobotDescription description)
    : script_(std::move(script)), description_(std::move(description)) {
  // at most two writes per read (the loop's command, then its safe command on a fault)
  commands_.reserve(2 * script_.size() + 2);
}

void ScriptedRobot::Connect() {
  connected_ = true;
  next_ = 0;
  sticky_ = IoStatus::kOk;
  reason_ = "";
  commands_.clear();
}

IoStatus ScriptedRobot::Stop(IoStatus status, const char* reason) noexcept {
  sticky_ = status;
  reason_ = reason;
  return status;
}

IoStatus ScriptedRobot::Read(Observation& obs) noexcept {
  if (!connected_) return Stop(IoStatus::kFailed, "scripted robot: Read before Connect");
  if (sticky_ != IoStatus::kOk) return sticky_;
  if (on_read_) on_read_(next_);
  if (next_ == fail_read_) return Stop(IoStatus::kFailed, fail_reason_);
  if (next_ >= static_cast<int>(script_.size())) return Stop(IoStatus::kFinished, "");
  obs = script_[static_cast<std::size_t>(next_++)];
  return next_ == static_cast<int>(script_.size()) ? Stop(IoStatus::kFinished, "") : IoStatus::kOk;
}

IoStatus ScriptedRobot::Write(const Command& cmd) noexcept {
  if (!connected_) return Stop(IoStatus::kFailed, "scripted robot: Write before Connect");
  if (sticky_ != IoStatus::kOk) return sticky_;
  if (commands_.size() == commands_.capacity())
    return Stop(IoStatus::kFailed, "scripted robot: more than two writes per read");
  commands_.push_back(cmd);
  return IoStatus::kOk;
}

void ScriptedRobot::FailAtRead(int read, const char* reason) {
  fail_read_ = read;
  fail_reason_ = reason;
}

}  // namespace slip::testing_support

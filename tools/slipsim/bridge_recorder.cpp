#include "tools/slipsim/bridge_recorder.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "engine/core/config_error.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

const char* ArmModeName(ArmMode mode) {
  switch (mode) {
    case ArmMode::kHold: return "hold";
    case ArmMode::kServoJoints: return "servo_joints";
    case ArmMode::kToolRotation: return "tool_rotation";
  }
  return "unknown";
}

}  // namespace

BridgeRecorder::BridgeRecorder(std::size_t ticks, bool log_commands, bool dry_run)
    : log_(log_commands), dry_run_(dry_run) {
  samples_.reserve(ticks);
}

void BridgeRecorder::Observe(const Observation& obs, const Controller& controller) {
  const ControllerTelemetry& tel = controller.Telemetry();
  BridgeSample s;
  s.time = obs.time;
  s.tool_rotation = obs.tool_rotation;
  s.estimate = tel.estimate;
  s.prediction_last = tel.has_prediction ? tel.prediction[kPredictionHorizon - 1]
                                         : std::numeric_limits<double>::quiet_NaN();
  s.gripper_position = obs.gripper.g_po;
  s.phase = tel.phase;
  // the command the loop sent on the tick that led here (none before the first tick)
  if (episode_ != nullptr && episode_->ticks() > 0) {
    const Command& c = episode_->loop().last_command();
    s.arm_mode = c.arm_mode;
    s.command_tool_rotation = c.tool_rotation;
    s.gripper_write = c.gripper_write;
    s.gripper_request = c.gripper_position;
    if (log_) {
      const char* verb = dry_run_ ? "would send" : "sent";
      if (c.arm_mode != logged_mode_)
        fmt::print(stderr, "bridge: t = {:.3f} s: {} arm {}{}\n", obs.time, verb, ArmModeName(c.arm_mode),
                   c.arm_mode == ArmMode::kToolRotation ? fmt::format(" to {:.2f} deg", c.tool_rotation * kRadToDeg)
                                                        : std::string());
      if (c.gripper_write)
        fmt::print(stderr, "bridge: t = {:.3f} s: {} gripper rPR {} rSP {} rFR {}\n", obs.time, verb,
                   int(c.gripper_position), int(c.gripper_speed), int(c.gripper_force));
      logged_mode_ = c.arm_mode;
    }
  }
  samples_.push_back(s);
}

void BridgeRecorder::WriteCsv(const std::string& file) const {
  std::ofstream out(file);
  if (!out) ThrowConfigError({file, 0, "", ""}, "cannot write the CSV file", "check the folder exists");
  out << "t_s,angle_deg,in_hand_angle_deg,tool_rotation_deg,estimate_deg,prediction_last_deg,normal_force_0_n,"
         "normal_force_1_n,gripper_position,phase,oracle,arm_command,command_tool_rotation_deg,gripper_request\n";
  auto deg = [](double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v * kRadToDeg) : std::string(); };
  for (const BridgeSample& s : samples_)
    out << fmt::format("{:.3f},,,{},{},{},,,{},{},0,{},{},{}\n", s.time, deg(s.tool_rotation), deg(s.estimate),
                       deg(s.prediction_last), static_cast<int>(s.gripper_position), ControllerPhaseName(s.phase),
                       ArmModeName(s.arm_mode),
                       s.arm_mode == ArmMode::kToolRotation ? deg(s.command_tool_rotation) : std::string(),
                       s.gripper_write ? std::to_string(s.gripper_request) : std::string());
}

}  // namespace slip::cli

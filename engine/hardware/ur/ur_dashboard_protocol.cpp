#include "engine/hardware/ur/ur_dashboard_protocol.h"

#include <utility>

namespace slip::hw::dashboard {
namespace {

constexpr std::pair<UrRobotMode, const char*> kRobotModes[] = {
    {UrRobotMode::kNoController, "NO_CONTROLLER"}, {UrRobotMode::kDisconnected, "DISCONNECTED"},
    {UrRobotMode::kConfirmSafety, "CONFIRM_SAFETY"}, {UrRobotMode::kBooting, "BOOTING"},
    {UrRobotMode::kPowerOff, "POWER_OFF"},         {UrRobotMode::kPowerOn, "POWER_ON"},
    {UrRobotMode::kIdle, "IDLE"},                  {UrRobotMode::kBackdrive, "BACKDRIVE"},
    {UrRobotMode::kRunning, "RUNNING"},            {UrRobotMode::kUpdatingFirmware, "UPDATING_FIRMWARE"},
};

constexpr std::pair<UrSafetyMode, const char*> kSafetyModes[] = {
    {UrSafetyMode::kNormal, "NORMAL"},
    {UrSafetyMode::kReduced, "REDUCED"},
    {UrSafetyMode::kProtectiveStop, "PROTECTIVE_STOP"},
    {UrSafetyMode::kRecovery, "RECOVERY"},
    {UrSafetyMode::kSafeguardStop, "SAFEGUARD_STOP"},
    {UrSafetyMode::kSystemEmergencyStop, "SYSTEM_EMERGENCY_STOP"},
    {UrSafetyMode::kRobotEmergencyStop, "ROBOT_EMERGENCY_STOP"},
    {UrSafetyMode::kViolation, "VIOLATION"},
    {UrSafetyMode::kFault, "FAULT"},
    {UrSafetyMode::kValidateJointId, "VALIDATE_JOINT_ID"},
    {UrSafetyMode::kUndefined, "UNDEFINED_SAFETY_MODE"},
    {UrSafetyMode::kAutomaticModeSafeguardStop, "AUTOMATIC_MODE_SAFEGUARD_STOP"},
    {UrSafetyMode::kSystemThreePositionEnablingStop, "SYSTEM_THREE_POSITION_ENABLING_STOP"},
};

}  // namespace

std::string FailedToExecute(std::string_view command) { return "Failed to execute: " + std::string(command); }

std::string CouldNotUnderstand(std::string_view command) {
  return "could not understand: '" + std::string(command) + "'";
}

const char* RobotModeName(UrRobotMode mode) noexcept {
  for (const auto& [m, name] : kRobotModes) {
    if (m == mode) return name;
  }
  return "UNKNOWN";
}

std::optional<UrRobotMode> ParseRobotModeName(std::string_view name) noexcept {
  for (const auto& [m, n] : kRobotModes) {
    if (name == n) return m;
  }
  return std::nullopt;
}

const char* SafetyModeName(UrSafetyMode mode) noexcept {
  for (const auto& [m, name] : kSafetyModes) {
    if (m == mode) return name;
  }
  return "UNKNOWN";
}

std::optional<UrSafetyMode> ParseSafetyModeName(std::string_view name) noexcept {
  for (const auto& [m, n] : kSafetyModes) {
    if (name == n) return m;
  }
  return std::nullopt;
}

}  // namespace slip::hw::dashboard

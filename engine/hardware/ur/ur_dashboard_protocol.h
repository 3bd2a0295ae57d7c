#pragma once
// The UR dashboard server's text protocol (TCP 29999): one command per line, one reply line each, the
// exact strings of the controller (CB3 / e-Series, as URCL and ur_rtde expect them).

#include <optional>
#include <string>
#include <string_view>

#include "engine/hardware/hardware_links.h"

namespace slip::hw::dashboard {

inline constexpr std::string_view kWelcome = "Connected: Universal Robots Dashboard Server";

inline constexpr std::string_view kPowerOn = "power on";
inline constexpr std::string_view kPowerOnReply = "Powering on";
inline constexpr std::string_view kPowerOff = "power off";
inline constexpr std::string_view kPowerOffReply = "Powering off";
inline constexpr std::string_view kBrakeRelease = "brake release";
inline constexpr std::string_view kBrakeReleaseReply = "Brake releasing";
inline constexpr std::string_view kRobotMode = "robotmode";
inline constexpr std::string_view kRobotModeReplyPrefix = "Robotmode: ";
inline constexpr std::string_view kSafetyMode = "safetymode";
inline constexpr std::string_view kSafetyModeReplyPrefix = "Safetymode: ";
inline constexpr std::string_view kPlay = "play";
inline constexpr std::string_view kPlayReply = "Starting program";
inline constexpr std::string_view kStop = "stop";
inline constexpr std::string_view kStopReply = "Stopped";
inline constexpr std::string_view kRunning = "running";
inline constexpr std::string_view kRunningReplyPrefix = "Program running: ";
inline constexpr std::string_view kProgramState = "programState";
inline constexpr std::string_view kClosePopup = "close popup";
inline constexpr std::string_view kClosePopupReply = "closing popup";
inline constexpr std::string_view kCloseSafetyPopup = "close safety popup";
inline constexpr std::string_view kCloseSafetyPopupReply = "closing safety popup";
inline constexpr std::string_view kUnlockProtectiveStop = "unlock protective stop";
inline constexpr std::string_view kUnlockProtectiveStopReply = "Protective stop releasing";
inline constexpr std::string_view kUnlockProtectiveStopTooEarly =
    "Cannot unlock protective stop until 5s after occurrence. Always inspect cause of protective stop before unlocking";
inline constexpr std::string_view kPolyscopeVersion = "PolyscopeVersion";
inline constexpr std::string_view kGetRobotModel = "get robot model";
inline constexpr std::string_view kQuit = "quit";
inline constexpr std::string_view kQuitReply = "Disconnected";

/// "Failed to execute: play" and kin.
std::string FailedToExecute(std::string_view command);
/// The reply to a command the server does not know: "could not understand: 'xyz'".
std::string CouldNotUnderstand(std::string_view command);

/// "RUNNING", "POWER_OFF", ... and back (nullopt for an unknown name).
const char* RobotModeName(UrRobotMode mode) noexcept;
std::optional<UrRobotMode> ParseRobotModeName(std::string_view name) noexcept;
/// "NORMAL", "PROTECTIVE_STOP", ... and back.
const char* SafetyModeName(UrSafetyMode mode) noexcept;
std::optional<UrSafetyMode> ParseSafetyModeName(std::string_view name) noexcept;

}  // namespace slip::hw::dashboard

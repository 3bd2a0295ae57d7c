#pragma once
// `slipsim bridge`: a controller on the real robot through HardwareRobot (UR RTDE + the control
// program, the 2F-85 over the URCap socket or Modbus RTU, the fingertips' serial stream). A dry run
// by default: it connects, reads everything, runs the controller and logs what it would send, and
// sends no motion (no control program either); --allow-motion sends. Exit codes: 0 the episode
// finished, 2 bad input (options, scene, model), 3 the episode stopped (a safety stop, a stale or
// broken link: one line says why), 4 a device could not be connected.

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "engine/core/controller_params.h"
#include "engine/hardware/robot/hardware_robot.h"
#include "engine/scenario/episode.h"

namespace slip::cli {

constexpr int kBridgeExitStopped = 3;
constexpr int kBridgeExitConnect = 4;

struct BridgeOptions {
  std::string scene;
  std::vector<std::string> set;
  std::string robot_ip;
  int rtde_port = 30004, secondary_port = 30002, dashboard_port = 29999, urcap_port = 63352;
  std::string gripper = "urcap";
  std::string tactile;
  std::string controller;
  std::vector<std::string> params;
  std::string model;
  std::string csv;
  bool allow_motion = false;
  double duration = -1.0;           // [s]; < 0: the scene's
  double frequency_hz = 0.0;        // [Hz] RTDE output rate; 0: every UR cycle (the controller's maximum)
  double workspace_m = 0.35;        // [m]
  double max_tool_rotation_deg = 180.0;
  double tactile_grace_ms = 0.0;    // [ms]
  int stale_arm_cycles = 2;
  bool quiet = false;
};

/// What the bridge runs: the controller and its parameters, the events, the goal and the robot's
/// configuration (its description from the arm's and gripper's URDFs).
struct BridgeSetup {
  std::string name;
  std::string controller;
  ControllerParams params;
  std::vector<EpisodeEvent> events;
  double target = 0.0;  // [rad]
  hw::HardwareRobotConfig robot;
};

/// Throws ConfigError on bad options or a bad scene.
BridgeSetup BridgeSetupFromOptions(const BridgeOptions& options);
/// The robot behind the options' links (the arm at --robot-ip, the gripper, the fingertips), not yet
/// connected. Throws ConfigError on bad options.
std::unique_ptr<hw::HardwareRobot> MakeHardwareRobot(const BridgeOptions& options, const hw::HardwareRobotConfig& config);
/// --robot-ip, the ports, --gripper, --tactile, --allow-motion and the client-side limits.
void AddHardwareLinkOptions(CLI::App* cmd, BridgeOptions& options);
/// Runs the episode; returns the exit code (0, kBridgeExitStopped, kBridgeExitConnect).
int RunBridge(const BridgeOptions& options);
void AddBridgeCommand(CLI::App& app);

}  // namespace slip::cli

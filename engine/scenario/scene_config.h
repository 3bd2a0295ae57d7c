#pragma once
// A scene file (YAML, schema in scenes/README.md) as plain settings.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/sim/arm_servo.h"
#include "engine/sim/world_config.h"

namespace slip {

struct ArmConfig {
  std::string urdf;                                   // resolved absolute path
  Eigen::Vector3d base_xyz = Eigen::Vector3d::Zero(); // [m] in the world
  double base_yaw = 0.0;                              // [rad] about world z
  std::vector<double> initial_joints;                 // [rad], RTDE order
  double control_rate_hz = 125.0;                     // 125 (CB3) or 500 (e-Series)
  double acceleration_limit = 14.0;                   // [rad/s^2]
  std::vector<double> target_joints;                  // [rad]; empty = hold the initial pose
};

struct GripperConfig {
  std::string urdf;                                   // resolved absolute path; empty = none
  std::string mount_link = "tool0";
  double grip_force = 60.0;                           // normal force per finger at the force limit [N]
};

struct ObjectConfig {
  std::string urdf;                                   // resolved absolute path
  bool in_grasp = true;                               // grasp frame between the pads, upright
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();      // [m] world position when not in grasp
};

struct SceneConfig {
  std::string file;                                   // the scene file
  std::string name;
  std::string description;
  uint64_t seed = 1;
  double duration = 1.0;                              // [s]
  WorldConfig world;
  bool ground = true;
  std::optional<ArmConfig> arm;
  std::optional<GripperConfig> gripper;
  std::vector<ObjectConfig> objects;
};

/// Reads a scene file. Unknown keys, wrong types, bad values and files that do not resolve
/// throw ConfigError with `file:line: key 'name': problem: hint`.
SceneConfig LoadScene(const std::string& file);

/// Resolves a path written in a scene: relative to the scene's folder, then to each of its
/// ancestors (so "assets/..." works from anywhere inside the repository). nullopt if absent.
std::optional<std::string> ResolveScenePath(const std::string& path, const std::string& scene_file);

}  // namespace slip

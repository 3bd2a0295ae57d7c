#pragma once
// A scene file (YAML, schema in scenes/README.md) as plain settings.

#include <Eigen/Core>
#include <cmath>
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

/// A slip experiment: the paper's procedure on the slip rig (arm, gripper and tactile pads come
/// with the rig; the scene names the object and the grasp).
struct SlipSceneConfig {
  std::string object_urdf;                            // resolved absolute path
  std::optional<int> opening_units;                   // open n units after the full grasp, or
  std::optional<double> grip_force;                   // hold this normal force per pad [N]
  double slope = 10.0 * M_PI / 180.0;                 // initial slope [rad]
  double seconds = 7.0;                               // free slip after the slope [s]
  std::string sensor_file;                            // tactile settings YAML; empty = built-in defaults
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
  std::optional<SlipSceneConfig> slip;                // a slip experiment instead of arm/gripper/objects
};

/// Reads a scene file. Unknown keys, wrong types, bad values and files that do not resolve
/// throw ConfigError with `file:line: key 'name': problem: hint`.
SceneConfig LoadScene(const std::string& file);

/// Resolves a path written in a scene: relative to the scene's folder, then to each of its
/// ancestors (so "assets/..." works from anywhere inside the repository). nullopt if absent.
std::optional<std::string> ResolveScenePath(const std::string& path, const std::string& scene_file);

}  // namespace slip

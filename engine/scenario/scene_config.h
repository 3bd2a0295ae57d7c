#pragma once
// A scene file (YAML, schema in scenes/README.md) as plain settings.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/fault_injecting_robot.h"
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

/// Latency in the control loop of a controlled experiment (defaults: the paper's hardware).
struct LatencyConfig {
  double tactile_frame_period = 0.010;  // [s] a new tactile frame every 10 ms (100 Hz)
  double ur_cycle = 0.008;              // [s] UR control cycle (8 ms CB3, 2 ms e-Series)
  double gripper_latency = 0.008;       // [s] from a register write to its effect
  double closing_speed = 0.150;         // [m/s] finger speed at speed register 255 (2F-85: 150 mm/s)
};

/// A controlled experiment on the simulated robot (SimRobot + a controller from the registry).
struct ExperimentSceneConfig {
  std::string object;                   // as written (an id or a path)
  std::string object_urdf;              // resolved absolute path
  bool bundled = false;                 // one of the eight objects of Table I
  double object_tilt = 0.0;             // [rad] the object starts turned this far in the grasp
  double control_rate_hz = 100.0;       // controller tick rate; the physics step divides its period
  double target = 90.0 * M_PI / 180.0;  // [rad] goal angle (offered to the controller as target_deg)
  std::optional<int> open_units;        // grasp: units opened after the full grasp (default: the object's
                                        // grid-searched opening for bundled objects)
  double slope = 10.0 * M_PI / 180.0;   // grasp: initial slope [rad]
  LatencyConfig latency;
  double duration = 10.0;               // [s] episode length
  std::string sensor_file;              // tactile settings YAML; empty = built-in defaults
};

/// The controller a scene runs, by registry name, with its parameters as text.
struct ControllerSceneConfig {
  std::string name;
  std::map<std::string, std::string> params;
};

/// Something that happens at a time of a controlled experiment.
struct SceneEvent {
  double time = 0.0;                            // [s] episode time
  std::optional<double> target;                 // [rad] new goal angle
  std::map<std::string, std::string> params;    // controller parameters changed while running
  int line = 0;                                 // where the event is written (for errors)
};

/// The metric names a scene's `metrics:` list may name (printed by `slipsim run`).
const std::vector<std::string>& ExperimentMetricNames();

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
  std::optional<ExperimentSceneConfig> experiment;    // a controlled experiment instead of the above
  std::optional<ControllerSceneConfig> controller;    // with an experiment: the controller it runs
  std::vector<SceneEvent> events;                     // with an experiment: timed changes
  std::vector<std::string> metrics;                   // with an experiment: metrics to report (empty = all)
  std::optional<FaultPlan> faults;                    // with an experiment: faults injected into its robot
};

/// Reads a scene file. Unknown keys, wrong types, bad values and files that do not resolve
/// throw ConfigError with `file:line: key 'name': problem: hint`.
SceneConfig LoadScene(const std::string& file);
/// The same with `overrides` ("dotted.key=value", value in YAML syntax, e.g.
/// experiment.target_deg=60 or controller.params.lookahead=10) applied to the file's tree first.
SceneConfig LoadScene(const std::string& file, const std::vector<std::string>& overrides);

/// Resolves a path written in a scene: relative to the scene's folder, then to each of its
/// ancestors (so "assets/..." works from anywhere inside the repository). nullopt if absent.
std::optional<std::string> ResolveScenePath(const std::string& path, const std::string& scene_file);

}  // namespace slip

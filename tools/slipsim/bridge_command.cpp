#include "tools/slipsim/bridge_command.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/hardware/fingertips/fingertip_link.h"
#include "engine/hardware/robot/hardware_robot.h"
#include "engine/hardware/robotiq/robotiq_modbus_link.h"
#include "engine/hardware/robotiq/robotiq_urcap_link.h"
#include "engine/hardware/ur/ur_arm_link.h"
#include "engine/scenario/episode.h"
#include "engine/scenario/experiment_scene.h"
#include "engine/scenario/scene_config.h"
#include "engine/sim/slip_rig.h"
#include "tools/slipsim/bridge_recorder.h"
#include "tools/slipsim/object_options.h"

namespace slip::cli {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::uint16_t Port(int port, const char* name) {
  if (port < 1 || port > 65535) throw ConfigError(fmt::format("--{}: {} is not a TCP port (1..65535)", name, port));
  return static_cast<std::uint16_t>(port);
}

void Line(const std::string& line) { std::fprintf(stderr, "bridge: %s\n", line.c_str()); }

}  // namespace

BridgeSetup BridgeSetupFromOptions(const BridgeOptions& o) {
  BridgeSetup setup;
  ExperimentConfig experiment;
  if (!o.scene.empty()) {
    SceneConfig scene = LoadScene(o.scene, o.set);
    if (!scene.experiment)
      throw ConfigError(o.scene + ": the bridge needs a scene with an 'experiment' block (scenes/stop/, scenes/dynamic/)");
    // another controller than the scene's: its parameters do not carry over (the experiment's do), as in `run`
    if (!o.controller.empty() && o.controller != scene.controller->name) {
      scene.controller->name = o.controller;
      scene.controller->params.clear();
    }
    experiment = ExperimentConfigFromScene(scene);
    setup.name = scene.name;
  } else {
    if (o.controller.empty()) throw ConfigError("bridge: give a scene or --controller NAME");
    experiment.robot.rig.object_urdf = ResolveObjectUrdf("train_b");  // the rig's robots only: no object is read
    experiment.robot.duration = 10.0;
    setup.name = o.controller;
  }
  if (!o.controller.empty() && o.controller != experiment.controller) {  // no scene
    experiment.controller = o.controller;
    experiment.params = ControllerParams({}, "--controller " + o.controller);
  }
  for (const std::string& p : o.params) {
    ControllerParams parsed({}, "--param");
    parsed.SetFromAssignment(p);
    for (const auto& [k, v] : parsed.values()) experiment.params.Set(k, v);
  }
  if (!o.model.empty()) experiment.params.Set("model", o.model);
  setup.controller = experiment.controller;
  setup.params = experiment.params;
  setup.events = experiment.events;
  setup.target = experiment.target;
  // the arm's and gripper's description from the URDFs the simulator reads
  RobotDescription d = DescribeSlipRig(experiment.robot.rig);
  d.tick_rate_hz = experiment.robot.tick_rate_hz;
  d.tactile_rate_hz = experiment.robot.rig.tactile.frame_rate_hz;
  hw::HardwareRobotConfig& r = setup.robot;
  r.description = d;
  r.allow_motion = o.allow_motion;
  r.duration = o.duration >= 0.0 ? o.duration : experiment.robot.duration;
  r.baseline_frames = experiment.robot.baseline_frames;
  r.tactile_grace = o.tactile_grace_ms * 1e-3;
  r.stale_arm_cycles = o.stale_arm_cycles;
  r.limits.workspace_half_extent = o.workspace_m;
  r.limits.max_tool_rotation = o.max_tool_rotation_deg * kDegToRad;
  return setup;
}

std::unique_ptr<hw::HardwareRobot> MakeHardwareRobot(const BridgeOptions& o, const hw::HardwareRobotConfig& config) {
  if (o.tactile.empty()) throw ConfigError("--tactile DEVICE: the fingertips' serial device is needed");
  hw::UrArmLinkConfig arm;
  arm.host = o.robot_ip;
  arm.rtde_port = Port(o.rtde_port, "rtde-port");
  arm.script_port = Port(o.secondary_port, "secondary-port");
  arm.dashboard_port = Port(o.dashboard_port, "dashboard-port");
  arm.allow_motion = config.allow_motion;
  arm.frequency_hz = o.frequency_hz;  // 0: every UR cycle
  arm.log = [](const char* line) { Line(line); };
  std::unique_ptr<hw::GripperLink> gripper;
  if (o.gripper == "urcap") {
    hw::RobotiqUrcapLinkConfig c;
    c.host = o.robot_ip;
    c.port = Port(o.urcap_port, "urcap-port");
    gripper = std::make_unique<hw::RobotiqUrcapLink>(c);
  } else if (o.gripper.rfind("modbus:", 0) == 0 && o.gripper.size() > 7) {
    hw::RobotiqModbusLinkConfig c;
    c.device = o.gripper.substr(7);
    gripper = std::make_unique<hw::RobotiqModbusLink>(c);
  } else {
    throw ConfigError("--gripper " + o.gripper + ": expected 'urcap' or 'modbus:DEVICE' (e.g. modbus:/dev/ttyUSB0)");
  }
  hw::FingertipLinkConfig tactile;
  tactile.device = o.tactile;
  tactile.frame_rate_hz = config.description.tactile_rate_hz;
  return std::make_unique<hw::HardwareRobot>(std::make_unique<hw::UrArmLink>(arm), std::move(gripper),
                                             std::make_unique<hw::FingertipLink>(tactile), config);
}

void AddHardwareLinkOptions(CLI::App* cmd, BridgeOptions& o) {
  cmd->add_option("--robot-ip", o.robot_ip, "The UR controller's address");
  cmd->add_option("--rtde-port", o.rtde_port, "RTDE port");
  cmd->add_option("--secondary-port", o.secondary_port, "Secondary URScript port (the control program goes here)");
  cmd->add_option("--dashboard-port", o.dashboard_port, "Dashboard port");
  cmd->add_option("--urcap-port", o.urcap_port, "Robotiq URCap gripper socket (with --gripper urcap)");
  cmd->add_option("--gripper", o.gripper, "urcap (through the controller) or modbus:DEVICE (USB RS-485)");
  cmd->add_option("--tactile", o.tactile, "The fingertips' serial device");
  cmd->add_flag("--allow-motion", o.allow_motion, "Send motion: upload the control program, servo, grip");
  cmd->add_option("--workspace-m", o.workspace_m, "Half side of the workspace box around the start TCP position [m]")
      ->check(CLI::Range(0.01, 2.0));
  cmd->add_option("--max-tool-rotation-deg", o.max_tool_rotation_deg,
                  "Largest tool rotation about the grasp axis from the start [deg]")
      ->check(CLI::Range(1.0, 360.0));
  cmd->add_option("--tactile-grace-ms", o.tactile_grace_ms,
                  "Wait this long after each arm state for a tactile frame (0 on the robot; against a lock-stepped serve, which sends each tick's frame before its state, up to 200)")
      ->check(CLI::Range(0.0, 200.0));
  cmd->add_option("--stale-arm-cycles", o.stale_arm_cycles,
                  "RTDE cycles without a state before the stop (2; more only for a slow simulator on a busy machine)")
      ->check(CLI::Range(1, 100));
}

int RunBridge(const BridgeOptions& o) {
  const BridgeSetup setup = BridgeSetupFromOptions(o);
  std::unique_ptr<Controller> controller = BuiltinControllers().Create(setup.controller, setup.params);
  if (controller->Info().reads_oracle)
    throw ConfigError("controller '" + setup.controller + "' reads the simulator's ground truth: not on the real robot");
  std::unique_ptr<hw::HardwareRobot> owned = MakeHardwareRobot(o, setup.robot);
  hw::HardwareRobot& robot = *owned;
  Line(fmt::format("{}: controller {} at {:.0f} Hz on {} ({})", setup.name, setup.controller,
                   setup.robot.description.tick_rate_hz, o.robot_ip,
                   o.allow_motion ? "MOTION ALLOWED" : "dry run: no motion is sent"));

  Episode episode(robot, *controller, setup.events, setup.target);
  BridgeRecorder recorder(static_cast<std::size_t>(setup.robot.duration * setup.robot.description.tick_rate_hz) + 16,
                          !o.quiet, !o.allow_motion);
  recorder.Watch(episode);
  episode.AddObserver(recorder);
  try {
    if (episode.Start())
      while (episode.Tick()) {
      }
  } catch (const hw::HardwareError& e) {
    robot.Disconnect();
    fmt::print(stderr, "bridge: could not connect: {}\n", e.what());
    return kBridgeExitConnect;
  }
  robot.Disconnect();
  if (!o.csv.empty()) recorder.WriteCsv(o.csv);
  const hw::ClientLimitStats& limits = robot.limits().stats();
  if (limits.total() > 0)
    Line(fmt::format("client limits: {} steps shortened to the speed limit; {} acceleration, {} joint-limit, {} workspace, "
                     "{} tool-rotation, {} non-finite holds; latest: {}",
                     limits.speed_limited, limits.acceleration_holds, limits.joint_limit_holds, limits.workspace_holds,
                     limits.tool_rotation_holds, limits.non_finite_holds, robot.limits().last_event()));
  const hw::HardwareRobotStats& stats = robot.stats();
  const std::string counts =
      fmt::format("{} ticks, {} motion commands {}, gripper requests {} sent, {} withheld", episode.ticks(),
                  robot.arm().motion_commands_sent(), o.allow_motion ? "sent" : "counted, not sent",
                  stats.gripper_writes_sent, stats.gripper_writes_withheld);
  if (episode.failed()) {
    fmt::print(stderr, "bridge: STOPPED at t = {:.3f} s: {} ({}; arm {}, gripper {})\n", episode.time(),
               episode.failure(), counts, stats.arm_stopped ? "stop sent" : "stop sent on a failed link, unconfirmed",
               stats.gripper_closed ? "closed" : "not closed");
    return kBridgeExitStopped;
  }
  fmt::print(stderr, "bridge: finished at t = {:.3f} s ({})\n", episode.time(), counts);
  return 0;
}

void AddBridgeCommand(CLI::App& app) {
  auto o = std::make_shared<BridgeOptions>();
  auto* cmd = app.add_subcommand(
      "bridge", "Run a controller on the real robot (UR5 + 2F-85 + fingertips); a dry run unless --allow-motion");
  cmd->add_option("scene", o->scene, "Experiment scene whose controller, parameters, events and duration to run");
  cmd->add_option("--set", o->set, "Override a scene key: dotted.key=value");
  AddHardwareLinkOptions(cmd, *o);
  cmd->get_option("--robot-ip")->required();
  cmd->get_option("--tactile")->required();
  cmd->add_option("--controller", o->controller, "Run this controller (instead of the scene's)");
  cmd->add_option("--param", o->params, "A controller parameter key=value (repeatable)");
  cmd->add_option("--model", o->model, "DPM model file (the controller's 'model' parameter)");
  cmd->add_option("--csv", o->csv, "Write the per-tick record (the columns of run --csv, then the commands)");
  cmd->add_option("--duration-s", o->duration, "Episode length [s] (default: the scene's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--frequency-hz", o->frequency_hz,
                  "RTDE output frequency [Hz], at least the scene's control rate (default 0: every UR cycle, 125 Hz on "
                  "a CB3, 500 Hz on an e-Series; the tool rotation servo steps once per state package)")
      ->check(CLI::Range(0.0, 500.0));
  cmd->add_flag("--quiet", o->quiet, "No line per command change");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] {
    const int code = RunBridge(*o);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace slip::cli

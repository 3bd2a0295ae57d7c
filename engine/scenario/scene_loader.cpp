#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <utility>

#include "engine/config/yaml_document.h"
#include "engine/config/yaml_reader.h"
#include "engine/core/config_error.h"
#include "engine/scenario/calibration.h"
#include "engine/scenario/scene_config.h"
#include "engine/sim/slip_rig.h"

namespace slip {
namespace {

constexpr const char* kFormat = "slipsim-scene-1";
constexpr double kDegToRad = M_PI / 180.0;

// the scene's own readers on top of the shared YAML reader
class SceneReader : public YamlReader {
 public:
  explicit SceneReader(std::string file) : YamlReader(std::move(file), "see scenes/README.md") {}
  using YamlReader::Number;

  double Number(const YAML::Node& map, const std::string& key, double fallback, double lo, double hi) const {
    return Number(map, key, fallback, Range{lo, hi});
  }

  // an optional list of `count` numbers (0 = any length); empty when the key is absent
  std::vector<double> OptionalNumbers(const YAML::Node& map, const std::string& key, size_t count) const {
    const YAML::Node n = map[key];
    if (!n) return {};
    return Numbers(n, key, count > 0 ? count : (n.IsSequence() ? n.size() : 1), Range{}, "[0, 0, 0]");
  }

  std::string Path(const YAML::Node& map, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n || !n.IsScalar()) Fail(n.IsDefined() ? n : map, key, "missing file path", "give a path to a URDF");
    const std::string raw = n.Scalar();
    const auto resolved = ResolveScenePath(raw, file());
    if (!resolved) Fail(n, key, "file '" + raw + "' not found", "paths are relative to the scene or the repository");
    return *resolved;
  }
};

WorldConfig ReadWorld(const SceneReader& r, const YAML::Node& n, bool& ground) {
  WorldConfig w;
  r.CheckMap(n, "world", {"dt_ms", "solver_iterations", "solver_residual", "solver_warm_start",
                         "gravity_m_per_s2", "collision_margin_mm", "ground"});
  w.dt = r.Number(n, "dt_ms", w.dt * 1e3, 0.01, 10.0) * 1e-3;
  w.solver_iterations = static_cast<int>(r.Number(n, "solver_iterations", w.solver_iterations, 1, 10000));
  w.residual_threshold = r.Number(n, "solver_residual", w.residual_threshold, 0.0, 1e-4);
  w.multibody_warm_start = r.Number(n, "solver_warm_start", w.multibody_warm_start, 0.0, 1.0);
  const auto g = r.OptionalNumbers(n, "gravity_m_per_s2", 3);
  if (!g.empty()) w.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  w.collision_margin = r.Number(n, "collision_margin_mm", w.collision_margin * 1e3, 0.01, 10.0) * 1e-3;
  ground = r.Bool(n, "ground", ground);
  return w;
}

// the object of a slip or experiment block: an id from `slipsim objects` or a URDF path
std::string ResolveSceneObject(const SceneReader& r, const YAML::Node& object, const std::string& file,
                               bool* bundled = nullptr) {
  if (!object.IsScalar()) r.Fail(object, "object", "expected an object id or a URDF path", "e.g. object: train_b");
  const std::string name = object.Scalar();
  const auto path = ResolveScenePath(name, file);
  auto in_assets = ResolveScenePath("assets/objects/" + name + "/" + name + ".urdf", file);
  if (!path && !in_assets && name.find('/') == std::string::npos && name.find(".urdf") == std::string::npos) {
    // an id in a scene outside the repository: the bundled objects of this build
    try {
      in_assets = ResolveObjectUrdf(name);
    } catch (const ConfigError&) {
    }
  }
  if (!path && !in_assets)
    r.Fail(object, "object", "no object '" + name + "'", "give an id from `slipsim objects` or an object URDF");
  if (bundled) *bundled = !path && in_assets;
  return path ? *path : *in_assets;
}

// a period [s] given in ms that the physics step must divide
double Period(const SceneReader& r, const YAML::Node& map, const std::string& key, double fallback, double dt) {
  const double period = r.Number(map, key, fallback * 1e3, 0.001, 1000.0) * 1e-3;
  const double ratio = period / dt;
  if (map[key] && std::abs(ratio - std::round(ratio)) > 1e-9)
    r.Fail(map[key], key, "the physics step (" + std::to_string(dt * 1e3) + " ms) does not divide it",
           "give a whole number of physics steps");
  return period;
}

// a map of scalar values as text (controller parameters)
std::map<std::string, std::string> ScalarMap(const SceneReader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) r.Fail(n, key, "expected a map of key: value", "e.g. " + key + ": {lookahead: 19}");
  std::map<std::string, std::string> out;
  for (const auto& kv : n) {
    if (!kv.second.IsScalar())
      r.Fail(kv.second, kv.first.Scalar(), "expected a plain value", "numbers, true/false or text");
    out[kv.first.Scalar()] = kv.second.Scalar();
  }
  return out;
}

ExperimentSceneConfig ReadExperiment(const SceneReader& r, const YAML::Node& n, const WorldConfig& world) {
  r.CheckMap(n, "experiment", {"object", "object_tilt_deg", "control_rate_hz", "target_deg", "grasp", "latency",
                               "duration_s", "sensor"});
  ExperimentSceneConfig e;
  const YAML::Node object = r.Required(n, "experiment", "object");
  e.object = object.Scalar();
  e.object_urdf = ResolveSceneObject(r, object, r.file(), &e.bundled);
  e.object_tilt = r.Number(n, "object_tilt_deg", 0.0, -180.0, 180.0) * kDegToRad;
  e.control_rate_hz = r.Number(n, "control_rate_hz", e.control_rate_hz, 1.0, 1000.0);
  const double ratio = 1.0 / (e.control_rate_hz * world.dt);
  if (std::abs(ratio - std::round(ratio)) > 1e-9)
    r.Fail(n["control_rate_hz"], "control_rate_hz", "the physics step does not divide the control period",
           "with dt_ms " + std::to_string(world.dt * 1e3) + " use e.g. 100 or 125 Hz");
  e.target = r.Number(n, "target_deg", e.target / kDegToRad, -360.0, 360.0) * kDegToRad;
  if (const YAML::Node g = n["grasp"]) {
    r.CheckMap(g, "grasp", {"open_units", "slope_deg"});
    if (g["open_units"]) e.open_units = r.Integer(g["open_units"], "open_units", 0, 255);
    e.slope = r.Number(g, "slope_deg", e.slope / kDegToRad, 0.0, 90.0) * kDegToRad;
  }
  if (!e.open_units && !e.bundled)
    r.Fail(object, "object", "an object of your own needs grasp: open_units",
           "find it with `slipsim gridsearch --object " + e.object + "`");
  if (const YAML::Node l = n["latency"]) {
    r.CheckMap(l, "latency", {"tactile_frame_period_ms", "ur_cycle_ms", "gripper_latency_ms",
                              "closing_speed_mm_per_s"});
    e.latency.tactile_frame_period = Period(r, l, "tactile_frame_period_ms", e.latency.tactile_frame_period, world.dt);
    e.latency.ur_cycle = Period(r, l, "ur_cycle_ms", e.latency.ur_cycle, world.dt);
    e.latency.gripper_latency = r.Number(l, "gripper_latency_ms", e.latency.gripper_latency * 1e3, 0.0, 1000.0) * 1e-3;
    e.latency.closing_speed =
        r.Number(l, "closing_speed_mm_per_s", e.latency.closing_speed * 1e3, 20.0, 10000.0) * 1e-3;
  }
  e.duration = r.Number(n, "duration_s", e.duration, Range{0.0, 3600.0, true});
  if (n["sensor"]) e.sensor_file = r.Path(n, "sensor");
  return e;
}

ControllerSceneConfig ReadController(const SceneReader& r, const YAML::Node& n) {
  r.CheckMap(n, "controller", {"name", "params"});
  ControllerSceneConfig c;
  const YAML::Node name = r.Required(n, "controller", "name");
  if (!name.IsScalar() || name.Scalar().empty()) r.Fail(name, "name", "expected a controller name", "e.g. dpm_stopper");
  c.name = name.Scalar();
  if (n["params"]) c.params = ScalarMap(r, n["params"], "params");
  return c;
}

std::vector<SceneEvent> ReadEvents(const SceneReader& r, const YAML::Node& n, double duration) {
  if (!n.IsSequence()) r.Fail(n, "events", "expected a list", "e.g. events: [{at_s: 2.0, target_deg: 60}]");
  std::vector<SceneEvent> events;
  for (const auto& e : n) {
    r.CheckMap(e, "events", {"at_s", "target_deg", "params"});
    SceneEvent ev;
    ev.line = e.Mark().line + 1;
    ev.time = r.Number(r.Required(e, "events", "at_s"), "at_s", Range{0.0, duration});
    if (e["target_deg"]) ev.target = r.Number(e["target_deg"], "target_deg", Range{-360.0, 360.0}) * kDegToRad;
    if (e["params"]) ev.params = ScalarMap(r, e["params"], "params");
    if (!ev.target && ev.params.empty()) r.Fail(e, "events", "an event changes nothing", "give target_deg or params");
    if (!events.empty() && ev.time < events.back().time)
      r.Fail(e["at_s"], "at_s", "events must be in time order", "sort them by at_s");
    events.push_back(ev);
  }
  return events;
}

std::vector<std::string> ReadMetrics(const SceneReader& r, const YAML::Node& n) {
  if (!n.IsSequence()) r.Fail(n, "metrics", "expected a list of metric names", "e.g. [offset_deg, stop_time_s]");
  std::vector<std::string> out;
  const auto& known = ExperimentMetricNames();
  for (const auto& m : n) {
    const std::string name = m.IsScalar() ? m.Scalar() : std::string();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      r.Fail(m, "metrics", "unknown metric '" + name + "'", "expected some of " + list);
    }
    out.push_back(name);
  }
  return out;
}

// the faults injected into an experiment's robot; times in the robot's clock, within the episode
FaultPlan ReadFaults(const SceneReader& r, const YAML::Node& n, double duration) {
  r.CheckMap(n, "faults", {"stale_state_s", "stale_state_reads", "drop_tactile_s", "drop_tactile_reads",
                           "protective_stop_s", "gripper_fault_s", "gripper_fault_code"});
  FaultPlan p;
  const Range in_episode{0.0, duration};
  const int kMaxReads = std::numeric_limits<int>::max();
  if (n["stale_state_s"]) p.stale_state_at = r.Number(n["stale_state_s"], "stale_state_s", in_episode);
  if (n["stale_state_reads"]) p.stale_state_reads = r.Integer(n["stale_state_reads"], "stale_state_reads", 1, kMaxReads);
  if (n["drop_tactile_s"]) p.drop_tactile_at = r.Number(n["drop_tactile_s"], "drop_tactile_s", in_episode);
  if (n["drop_tactile_reads"])
    p.drop_tactile_reads = r.Integer(n["drop_tactile_reads"], "drop_tactile_reads", 1, kMaxReads);
  if (n["protective_stop_s"]) p.protective_stop_at = r.Number(n["protective_stop_s"], "protective_stop_s", in_episode);
  if (n["gripper_fault_s"]) p.gripper_fault_at = r.Number(n["gripper_fault_s"], "gripper_fault_s", in_episode);
  if (n["gripper_fault_code"])
    p.gripper_fault = static_cast<std::uint8_t>(r.Integer(n["gripper_fault_code"], "gripper_fault_code", 1, 255));
  // a count or a code without its fault's time does nothing: say so rather than ignore it
  const std::pair<const char*, const char*> needs[] = {{"stale_state_reads", "stale_state_s"},
                                                       {"drop_tactile_reads", "drop_tactile_s"},
                                                       {"gripper_fault_code", "gripper_fault_s"}};
  for (const auto& [key, time_key] : needs)
    if (n[key] && !n[time_key])
      r.Fail(n[key], key, std::string("has no effect without ") + time_key, std::string("add ") + time_key);
  if (p.stale_state_at < 0.0 && p.drop_tactile_at < 0.0 && p.protective_stop_at < 0.0 && p.gripper_fault_at < 0.0)
    r.Fail(n, "faults", "no fault is scheduled",
           "give one of stale_state_s, drop_tactile_s, protective_stop_s, gripper_fault_s");
  return p;
}

// --set a.b.c=value: the value (YAML syntax) replaces or adds the key in the file's tree
void ApplyOverride(YAML::Node root, const std::string& file, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(file + ": --set '" + assignment + "': expected dotted.key=value");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": --set '" + assignment + "': the value is not YAML (" + e.msg + ")");
  }
  std::vector<std::string> keys;
  for (size_t start = 0;;) {
    const size_t dot = path.find('.', start);
    keys.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (keys.back().empty()) throw ConfigError(file + ": --set '" + assignment + "': empty key in '" + path + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node node = root;
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    const std::string& k = keys[i];
    if (node.IsSequence()) {
      char* end = nullptr;
      const long index = std::strtol(k.c_str(), &end, 10);
      if (*end != '\0' || index < 0 || static_cast<size_t>(index) >= node.size())
        throw ConfigError(file + ": --set '" + assignment + "': '" + k + "' is not an index of the list");
      node.reset(node[static_cast<size_t>(index)]);
      continue;
    }
    if (node[k] && !node[k].IsMap() && !node[k].IsSequence())
      throw ConfigError(file + ": --set '" + assignment + "': '" + k + "' is not a section");
    if (!node[k]) node[k] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[k]);
  }
  if (node.IsSequence()) throw ConfigError(file + ": --set '" + assignment + "': cannot set a list item's key this way");
  node[keys.back()] = value;
}

std::vector<double> Degrees(const std::vector<double>& deg) {
  std::vector<double> out;
  for (double d : deg) out.push_back(d * kDegToRad);
  return out;
}

}  // namespace

std::optional<std::string> ResolveScenePath(const std::string& path, const std::string& scene_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (p.is_absolute()) return fs::is_regular_file(p, ec) ? std::optional<std::string>(p.string()) : std::nullopt;
  for (fs::path dir = fs::absolute(scene_file, ec).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / p, ec)) return (dir / p).lexically_normal().string();
    if (dir == dir.root_path()) break;
  }
  return std::nullopt;
}

const std::vector<std::string>& ExperimentMetricNames() {
  static const std::vector<std::string> names = {
      "final_angle_deg", "offset_deg", "max_angle_deg", "stop_time_s", "max_tool_rotation_deg",
      "max_orientation_drift_deg", "step_latency_p50_us", "step_latency_p99_us", "wall_time_s"};
  return names;
}

SceneConfig LoadScene(const std::string& file) { return LoadScene(file, {}); }

SceneConfig LoadScene(const std::string& file, const std::vector<std::string>& overrides) {
  YAML::Node tree = LoadYamlMap(file, "scene file", "see scenes/README.md");
  for (const std::string& o : overrides) ApplyOverride(tree, file, o);
  const YAML::Node root = tree;
  SceneReader r(file);
  r.CheckMap(root, "scene", {"format", "name", "description", "seed", "duration_s", "world", "arm", "gripper", "objects",
                       "slip", "experiment", "controller", "events", "metrics", "faults"});
  const std::string format = r.Text(root, "format", "");
  if (format != kFormat) r.Fail(root["format"], "format", "unsupported format '" + format + "'", std::string("expected ") + kFormat);

  SceneConfig s;
  s.file = file;
  s.name = r.Text(root, "name", std::filesystem::path(file).stem().string());
  s.description = r.Text(root, "description", "");
  s.seed = static_cast<uint64_t>(r.Number(root, "seed", 1, 0, 4294967295.0));
  s.duration = r.Number(root, "duration_s", s.duration, 0.0, 3600.0);
  if (root["world"]) s.world = ReadWorld(r, root["world"], s.ground);

  if (const YAML::Node a = root["arm"]) {
    r.CheckMap(a, "arm", {"urdf", "base_xyz_m", "base_yaw_deg", "initial_joints_deg", "control_rate_hz",
                      "acceleration_limit_deg_per_s2", "target_joints_deg"});
    ArmConfig arm;
    arm.urdf = r.Path(a, "urdf");
    const auto xyz = r.OptionalNumbers(a, "base_xyz_m", 3);
    if (!xyz.empty()) arm.base_xyz = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    arm.base_yaw = r.Number(a, "base_yaw_deg", 0.0, -360.0, 360.0) * kDegToRad;
    arm.initial_joints = Degrees(r.OptionalNumbers(a, "initial_joints_deg", 0));
    arm.target_joints = Degrees(r.OptionalNumbers(a, "target_joints_deg", 0));
    arm.control_rate_hz = r.Number(a, "control_rate_hz", arm.control_rate_hz, 1.0, 1000.0);
    arm.acceleration_limit = r.Number(a, "acceleration_limit_deg_per_s2", arm.acceleration_limit / kDegToRad, 1.0,
                                      1e5) * kDegToRad;
    // rates are declared and checked: the physics step divides the control period exactly
    const double ratio = 1.0 / (arm.control_rate_hz * s.world.dt);
    if (std::abs(ratio - std::round(ratio)) > 1e-9)
      r.Fail(a["control_rate_hz"], "control_rate_hz", "the physics step does not divide the control period",
             "with dt_ms " + std::to_string(s.world.dt * 1e3) + " use e.g. 125 or 500 Hz");
    s.arm = arm;
  }
  if (const YAML::Node g = root["gripper"]) {
    r.CheckMap(g, "gripper", {"urdf", "mount_link", "grip_force_n"});
    GripperConfig grip;
    grip.urdf = r.Path(g, "urdf");
    grip.mount_link = r.Text(g, "mount_link", grip.mount_link);
    grip.grip_force = r.Number(g, "grip_force_n", grip.grip_force, 0.0, 235.0);
    if (!s.arm) r.Fail(g, "gripper", "a gripper needs an arm", "add an 'arm' section");
    s.gripper = grip;
  }
  if (const YAML::Node objects = root["objects"]) {
    if (!objects.IsSequence()) r.Fail(objects, "objects", "expected a list", "- urdf: ...");
    for (const auto& o : objects) {
      r.CheckMap(o, "objects", {"urdf", "in_grasp", "xyz_m"});
      ObjectConfig obj;
      obj.urdf = r.Path(o, "urdf");
      obj.in_grasp = r.Bool(o, "in_grasp", true);
      const auto xyz = r.OptionalNumbers(o, "xyz_m", 3);
      if (!xyz.empty()) obj.xyz = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      if (obj.in_grasp && !s.gripper) r.Fail(o, "in_grasp", "in_grasp needs a gripper", "add a 'gripper' section");
      s.objects.push_back(obj);
    }
  }
  if (const YAML::Node n = root["slip"]) {
    r.CheckMap(n, "slip", {"object", "open_units", "grip_force_n", "slope_deg", "seconds", "sensor"});
    if (s.arm || s.gripper || !s.objects.empty())
      r.Fail(n, "slip", "a slip scene brings its own arm, gripper and object", "drop arm, gripper and objects");
    SlipSceneConfig slip;
    bool bundled = false;
    slip.object_urdf = ResolveSceneObject(r, r.Required(n, "slip", "object"), file, &bundled);
    if (n["open_units"]) slip.opening_units = r.Integer(n["open_units"], "open_units", 0, 255);
    if (n["grip_force_n"]) slip.grip_force = r.Number(n["grip_force_n"], "grip_force_n", Range{0.0, 235.0});
    // neither: a bundled object opens by its calibrated (grid-searched) opening, at the calibration's step
    if (!slip.opening_units && !slip.grip_force && bundled) {
      slip.opening_units = ActiveCalibration().OpeningUnits(std::filesystem::path(slip.object_urdf).stem().string());
      if (slip.opening_units)
        if (const auto mismatch = CalibratedStepMismatch(s.world.dt))
          r.Fail(n, "slip", *mismatch, "give open_units (or grip_force_n) for this step");
    }
    if (slip.opening_units.has_value() == slip.grip_force.has_value())
      r.Fail(n, "slip", "give exactly one of open_units and grip_force_n", "the grasp is either opened or held");
    slip.slope = r.Number(n, "slope_deg", slip.slope / kDegToRad, 0.0, 90.0) * kDegToRad;
    slip.seconds = r.Number(n, "seconds", slip.seconds, 0.0, 600.0);
    if (n["sensor"]) slip.sensor_file = r.Path(n, "sensor");
    s.slip = slip;
  }
  if (const YAML::Node n = root["experiment"]) {
    if (s.arm || s.gripper || !s.objects.empty() || s.slip)
      r.Fail(n, "experiment", "a controlled experiment brings its own arm, gripper and object",
             "drop arm, gripper, objects and slip");
    if (root["duration_s"]) r.Fail(root["duration_s"], "duration_s", "an experiment's length is experiment.duration_s",
                                   "move duration_s into the experiment block");
    s.experiment = ReadExperiment(r, n, s.world);
    s.duration = s.experiment->duration;
    s.controller = ReadController(r, r.Required(root, "scene", "controller"));
    if (root["events"]) s.events = ReadEvents(r, root["events"], s.experiment->duration);
    if (root["metrics"]) s.metrics = ReadMetrics(r, root["metrics"]);
    if (root["faults"]) s.faults = ReadFaults(r, root["faults"], s.experiment->duration);
  } else {
    for (const char* key : {"controller", "events", "metrics", "faults"})
      if (root[key]) r.Fail(root[key], key, "only a controlled experiment has a controller, events, metrics and faults",
                            "add an 'experiment' block");
  }
  return s;
}

}  // namespace slip

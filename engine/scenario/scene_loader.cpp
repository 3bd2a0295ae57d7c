#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "engine/config/yaml_document.h"
#include "engine/config/yaml_reader.h"
#include "engine/core/config_error.h"
#include "engine/scenario/scene_config.h"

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
  r.CheckMap(n, "world", {"dt_ms", "solver_iterations", "gravity_m_per_s2", "collision_margin_mm", "ground"});
  w.dt = r.Number(n, "dt_ms", w.dt * 1e3, 0.01, 10.0) * 1e-3;
  w.solver_iterations = static_cast<int>(r.Number(n, "solver_iterations", w.solver_iterations, 1, 10000));
  const auto g = r.OptionalNumbers(n, "gravity_m_per_s2", 3);
  if (!g.empty()) w.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  w.collision_margin = r.Number(n, "collision_margin_mm", w.collision_margin * 1e3, 0.01, 10.0) * 1e-3;
  ground = r.Bool(n, "ground", ground);
  return w;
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

SceneConfig LoadScene(const std::string& file) {
  const YAML::Node root = LoadYamlMap(file, "scene file", "see scenes/README.md");
  SceneReader r(file);
  r.CheckMap(root, "scene", {"format", "name", "description", "seed", "duration_s", "world", "arm", "gripper", "objects",
                       "slip"});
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
    const YAML::Node object = r.Required(n, "slip", "object");
    const std::string name = object.Scalar();
    const auto path = ResolveScenePath(name, file);
    const auto bundled = ResolveScenePath("assets/objects/" + name + "/" + name + ".urdf", file);
    if (!path && !bundled)
      r.Fail(object, "object", "no object '" + name + "'", "give an id from `slipsim objects` or an object URDF");
    slip.object_urdf = path ? *path : *bundled;
    if (n["open_units"]) slip.opening_units = r.Integer(n["open_units"], "open_units", 0, 255);
    if (n["grip_force_n"]) slip.grip_force = r.Number(n["grip_force_n"], "grip_force_n", Range{0.0, 235.0});
    if (slip.opening_units.has_value() == slip.grip_force.has_value())
      r.Fail(n, "slip", "give exactly one of open_units and grip_force_n", "the grasp is either opened or held");
    slip.slope = r.Number(n, "slope_deg", slip.slope / kDegToRad, 0.0, 90.0) * kDegToRad;
    slip.seconds = r.Number(n, "seconds", slip.seconds, 0.0, 600.0);
    if (n["sensor"]) slip.sensor_file = r.Path(n, "sensor");
    s.slip = slip;
  }
  return s;
}

}  // namespace slip

#include "engine/dpm/domain_randomization.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/config/yaml_document.h"
#include "engine/config/yaml_reader.h"
#include "engine/sim/object_defaults.h"

namespace slip {
namespace {

constexpr const char* kFormat = "slipsim-randomization-1";
constexpr const char* kSchemaHint = "see README \"Domain randomization\"";
constexpr double kStrokeClearance = 0.005;  // the gripper must still close onto the widest object [m]
constexpr double kMinLength = 0.06;         // a grasp 25 mm up the object and a COM above it [m]
constexpr double kMaxLength = 0.30;         // the far end swings past the palm as it turns [m]

// a [min, max] list under `map[key]` (the fallback when absent), each end in `range`, min <= max
DrawRange ReadRange(const YamlReader& r, const YAML::Node& map, const std::string& key, DrawRange fallback,
                    Range range) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  const std::vector<double> v = r.Numbers(n, key, 2, range, "[min, max]");
  if (v[0] > v[1]) r.Fail(n, key, fmt::format("min {} is above max {}", v[0], v[1]), "give [min, max] with min <= max");
  return {v[0], v[1]};
}

DrawIntRange ReadIntRange(const YamlReader& r, const YAML::Node& map, const std::string& key, DrawIntRange fallback,
                          int lo, int hi) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  if (!n.IsSequence() || n.size() != 2) r.Fail(n, key, "expected a list of 2 integers", "e.g. [min, max]");
  const int a = r.Integer(n[0], key, lo, hi), b = r.Integer(n[1], key, lo, hi);
  if (a > b) r.Fail(n, key, fmt::format("min {} is above max {}", a, b), "give [min, max] with min <= max");
  return {a, b};
}

// name -> weight, names from `known`, weights >= 0, at least one > 0
std::map<std::string, double> ReadWeights(const YamlReader& r, const YAML::Node& map, const std::string& key,
                                          const std::map<std::string, double>& fallback,
                                          const std::vector<std::string>& known) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  if (!n.IsMap() || n.size() == 0) r.Fail(n, key, "expected a map of names to weights", "e.g. {cylinder: 1, bottle: 2}");
  std::map<std::string, double> out;
  double total = 0.0;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      r.Fail(kv.first, key, "unknown name '" + name + "'", "expected one of " + list);
    }
    out[name] = r.Number(kv.second, key + "." + name, kNonNegative);
    total += out[name];
  }
  if (total <= 0.0) r.Fail(n, key, "every weight is zero", "give at least one weight > 0");
  return out;
}

std::vector<std::string> ShapeList() { return {"cylinder", "prism", "bottle", "tube"}; }

std::vector<std::string> MaterialList() {
  std::vector<std::string> out;
  for (const MaterialPreset& p : MaterialPresets()) out.push_back(p.name);
  return out;
}

}  // namespace

const char* DomainShapeNames() { return "cylinder, prism, bottle, tube"; }

DomainRandomization ReadDomainRandomization(const std::string& path) {
  const YAML::Node root = LoadYamlMap(path, "randomization spec", kSchemaHint);
  const YamlReader r(path, kSchemaHint);
  r.CheckMap(root, "randomization", {"format", "pool_size", "shapes", "materials", "object", "demo"});
  const YAML::Node format = r.Required(root, "randomization", "format");
  if (!format.IsScalar() || format.Scalar() != kFormat)
    r.Fail(format, "format", "not a randomization spec", std::string("expected format: ") + kFormat);

  DomainRandomization d;
  d.source = path;
  if (root["pool_size"]) d.pool_size = r.Integer(root["pool_size"], "pool_size", 1, 1000000);
  d.shapes = ReadWeights(r, root, "shapes", d.shapes, ShapeList());
  d.materials = ReadWeights(r, root, "materials", d.materials, MaterialList());

  const YAML::Node o = root["object"];
  if (o) {
    r.CheckMap(o, "object", {"radius_m", "length_m", "mass_kg", "com_offset_m", "friction_scale", "patch_scale",
                             "prism_sides", "bottle_neck_radius_ratio", "bottle_neck_length_ratio", "tube_wall_m"});
    d.radius = ReadRange(r, o, "radius_m", d.radius, {0.0, (kGripperStroke - kStrokeClearance) / 2.0, true});
    d.length = ReadRange(r, o, "length_m", d.length, {kMinLength, kMaxLength});
    d.mass = ReadRange(r, o, "mass_kg", d.mass, kPositive);
    d.com_offset = ReadRange(r, o, "com_offset_m", d.com_offset, {-0.05, 0.05});
    d.friction_scale = ReadRange(r, o, "friction_scale", d.friction_scale, {0.0, 2.0, true});
    d.patch_scale = ReadRange(r, o, "patch_scale", d.patch_scale, {0.0, 2.0, true});
    d.prism_sides = ReadIntRange(r, o, "prism_sides", d.prism_sides, 4, 32);
    if (d.prism_sides.min == d.prism_sides.max && d.prism_sides.min % 2 != 0)
      r.Fail(o["prism_sides"], "prism_sides", "no even n in the range",
             "a prism needs a flat face on each pad: an even number of sides");
    d.neck_radius_ratio = ReadRange(r, o, "bottle_neck_radius_ratio", d.neck_radius_ratio, {0.1, 0.9});
    d.neck_length_ratio = ReadRange(r, o, "bottle_neck_length_ratio", d.neck_length_ratio, {0.05, 0.5});
    d.wall_thickness = ReadRange(r, o, "tube_wall_m", d.wall_thickness, kPositive);
    if (d.wall_thickness.max >= d.radius.min)
      r.Fail(o["tube_wall_m"] ? o["tube_wall_m"] : o, "tube_wall_m",
             fmt::format("a wall of {} m is as thick as the smallest radius {} m", d.wall_thickness.max, d.radius.min),
             "keep tube_wall_m below radius_m");
  }
  const YAML::Node m = root["demo"];
  if (m) {
    r.CheckMap(m, "demo", {"grasp_offset_m", "tilt_rad", "friction_scale", "opening_offset_units",
                           "baseline_spread_counts", "noise_sigma_counts"});
    d.grasp_offset = ReadRange(r, m, "grasp_offset_m", d.grasp_offset, {-0.01, 0.01});
    d.tilt = ReadRange(r, m, "tilt_rad", d.tilt, {-0.5, 0.5});
    d.demo_friction_scale = ReadRange(r, m, "friction_scale", d.demo_friction_scale, {0.0, 2.0, true});
    d.opening_offset = ReadIntRange(r, m, "opening_offset_units", d.opening_offset, -15, 15);
    d.baseline_spread = ReadRange(r, m, "baseline_spread_counts", d.baseline_spread, {0.0, 1000.0});
    d.noise_sigma = ReadRange(r, m, "noise_sigma_counts", d.noise_sigma, {0.0, 1000.0});
  }
  return d;
}

}  // namespace slip

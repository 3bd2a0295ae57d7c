#include "engine/sim/contact_sidecar.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "engine/config/yaml_document.h"
#include "engine/core/config_error.h"

namespace slip {
namespace {

constexpr const char* kFormat = "slipsim-contact-1";

ErrorSite SiteOf(const std::string& file, const YAML::Node& node, const std::string& key) {
  return ErrorSite{file, node.Mark().line + 1, "key", key};
}

void RejectUnknownKeys(const std::string& file, const YAML::Node& map,
                       const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      ThrowConfigError(SiteOf(file, kv.first, key), "unknown key", "expected one of " + list);
    }
  }
}

double ReadNumber(const std::string& file, const YAML::Node& map, const std::string& key,
                  double fallback, double min_value) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    ThrowConfigError(SiteOf(file, n, key), "not a number: '" + n.as<std::string>("?") + "'",
                     "give a plain decimal number");
  }
  if (!std::isfinite(v) || v < min_value)
    ThrowConfigError(SiteOf(file, n, key), "value " + n.as<std::string>() + " out of range",
                     "must be finite and >= " + std::to_string(min_value));
  return v;
}

bool ReadBool(const std::string& file, const YAML::Node& map, const std::string& key, bool fallback) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    ThrowConfigError(SiteOf(file, n, key), "not a boolean", "use true or false");
  }
}

std::string ReadString(const std::string& file, const YAML::Node& map, const std::string& key,
                       const std::string& fallback) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  if (!n.IsScalar()) ThrowConfigError(SiteOf(file, n, key), "not a string", "give a scalar");
  return n.as<std::string>();
}

ContactMaterial ReadMaterial(const std::string& file, const YAML::Node& n) {
  RejectUnknownKeys(file, n,
                    {"lateral_friction", "spinning_friction_m", "rolling_friction_m", "restitution",
                     "contact_stiffness_n_per_m", "contact_damping_n_s_per_m", "patch_length_mm",
                     "patch_width_mm", "deformable"});
  ContactMaterial m;
  m.lateral_friction = ReadNumber(file, n, "lateral_friction", m.lateral_friction, 0.0);
  m.spinning_friction = ReadNumber(file, n, "spinning_friction_m", m.spinning_friction, 0.0);
  m.rolling_friction = ReadNumber(file, n, "rolling_friction_m", m.rolling_friction, 0.0);
  m.restitution = ReadNumber(file, n, "restitution", m.restitution, 0.0);
  m.contact_stiffness = ReadNumber(file, n, "contact_stiffness_n_per_m", m.contact_stiffness, 0.0);
  m.contact_damping = ReadNumber(file, n, "contact_damping_n_s_per_m", m.contact_damping, 0.0);
  m.patch_length = ReadNumber(file, n, "patch_length_mm", 0.0, 0.0) * 1e-3;
  m.patch_width = ReadNumber(file, n, "patch_width_mm", 0.0, 0.0) * 1e-3;
  m.deformable = ReadBool(file, n, "deformable", m.deformable);
  m.from_sidecar = true;
  return m;
}

ObjectInfo ReadObject(const std::string& file, const YAML::Node& n) {
  RejectUnknownKeys(file, n,
                    {"id", "description", "paper_object", "mass_kg", "surface_radius_mm",
                     "deformable", "grasp_frame", "com_distance_mm"});
  ObjectInfo o;
  o.id = ReadString(file, n, "id", "");
  o.description = ReadString(file, n, "description", "");
  o.paper_object = static_cast<int>(ReadNumber(file, n, "paper_object", 0.0, 0.0));
  o.mass = ReadNumber(file, n, "mass_kg", 0.0, 0.0);
  o.surface_radius = ReadNumber(file, n, "surface_radius_mm", 0.0, 0.0) * 1e-3;
  o.deformable = ReadBool(file, n, "deformable", false);
  o.grasp_frame = ReadString(file, n, "grasp_frame", o.grasp_frame);
  o.com_distance = ReadNumber(file, n, "com_distance_mm", 0.0, 0.0) * 1e-3;
  return o;
}

}  // namespace

std::string ContactSidecarPath(const std::string& urdf_file) {
  std::filesystem::path p(urdf_file);
  p.replace_extension(".contact.yaml");
  return p.string();
}

ContactSidecar LoadContactSidecar(const std::string& file) {
  const YAML::Node root = LoadYamlMap(file, "contact sidecar", "see assets/README.md");
  RejectUnknownKeys(file, root, {"format", "links", "object"});
  const std::string format = ReadString(file, root, "format", "");
  if (format != kFormat)
    ThrowConfigError({file, root["format"] ? root["format"].Mark().line + 1 : 0, "key", "format"},
                     "unsupported format '" + format + "'", std::string("expected ") + kFormat);

  ContactSidecar out;
  if (const YAML::Node links = root["links"]) {
    if (!links.IsMap()) ThrowConfigError(SiteOf(file, links, "links"), "not a map", "link name -> material");
    for (const auto& kv : links) out.links[kv.first.as<std::string>()] = ReadMaterial(file, kv.second);
  }
  if (const YAML::Node object = root["object"]) out.object = ReadObject(file, object);
  return out;
}

}  // namespace slip

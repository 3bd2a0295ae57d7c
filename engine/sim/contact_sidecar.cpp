#include "engine/sim/contact_sidecar.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/config/yaml_document.h"
#include "engine/config/yaml_reader.h"
#include "engine/core/config_error.h"

namespace slip {
namespace {

constexpr const char* kFormat = "slipsim-contact-1";
constexpr double kDegToRad = M_PI / 180.0;

std::set<std::string> KeysOf(const YAML::Node& map) {
  std::set<std::string> keys;
  for (const auto& kv : map) keys.insert(kv.first.Scalar());
  return keys;
}

ContactMaterial ReadMaterial(const YamlReader& r, const std::string& link, const YAML::Node& n) {
  r.CheckMap(n, link,
                    {"lateral_friction", "spinning_friction_m", "rolling_friction_m", "restitution",
                     "contact_stiffness_n_per_m", "contact_damping_n_s_per_m", "patch_length_mm",
                     "patch_width_mm", "deformable", "rubber"});
  ContactMaterial m;
  m.lateral_friction = r.Number(n, "lateral_friction", m.lateral_friction, kNonNegative);
  m.spinning_friction = r.Number(n, "spinning_friction_m", m.spinning_friction, kNonNegative);
  m.rolling_friction = r.Number(n, "rolling_friction_m", m.rolling_friction, kNonNegative);
  m.restitution = r.Number(n, "restitution", m.restitution, kNonNegative);
  m.contact_stiffness = r.Number(n, "contact_stiffness_n_per_m", m.contact_stiffness, kNonNegative);
  m.contact_damping = r.Number(n, "contact_damping_n_s_per_m", m.contact_damping, kNonNegative);
  m.patch_length = r.Number(n, "patch_length_mm", 0.0, kNonNegative) * 1e-3;
  m.patch_width = r.Number(n, "patch_width_mm", 0.0, kNonNegative) * 1e-3;
  m.deformable = r.Bool(n, "deformable", m.deformable);
  if (const YAML::Node rubber = n["rubber"]) {
    r.CheckMap(rubber, link + ".rubber", {"kinetic_ratio", "rate_strengthening", "reference_slip_speed_mm_s"});
    RubberPadFriction law;
    const std::string section = link + ".rubber";
    auto number = [&](const char* key, Range range) { return r.Number(r.Required(rubber, section, key), key, range); };
    law.kinetic_ratio = number("kinetic_ratio", Range{0.0, 1.0, true});
    law.rate_strengthening = number("rate_strengthening", kNonNegative);
    law.reference_speed =
        number("reference_slip_speed_mm_s", Range{0.0, std::numeric_limits<double>::infinity(), true}) * 1e-3;
    m.rubber = law;
  }
  m.from_sidecar = true;
  return m;
}

std::array<double, 3> ReadTriple(const YamlReader& r, const YAML::Node& n, const std::string& key, double scale) {
  const std::vector<double> v = r.Numbers(n, key, 3, Range{}, "[0, 0, -30]");
  return {v[0] * scale, v[1] * scale, v[2] * scale};
}

ObjectInfo ReadObject(const YamlReader& r, const YAML::Node& n) {
  r.CheckMap(n, "object",
                    {"id", "description", "paper_object", "mass_kg", "surface_radius_mm", "deformable",
                     "grasp_frame", "grasp_xyz_mm", "grasp_rpy_deg", "com_distance_mm", "material"});
  if (n["grasp_frame"] && (n["grasp_xyz_mm"] || n["grasp_rpy_deg"]))
    r.Fail(n["grasp_frame"], "grasp_frame", "given together with grasp_xyz_mm / grasp_rpy_deg",
           "name a grasp link of the URDF or give the grasp pose in the body link, not both");
  ObjectInfo o;
  o.id = r.Text(n, "id", "");
  o.description = r.Text(n, "description", "");
  o.paper_object = static_cast<int>(r.Number(n, "paper_object", 0.0, kNonNegative));
  o.mass = r.Number(n, "mass_kg", 0.0, kNonNegative);
  o.surface_radius = r.Number(n, "surface_radius_mm", 0.0, kNonNegative) * 1e-3;
  o.deformable = r.Bool(n, "deformable", false);
  o.grasp_frame = r.Text(n, "grasp_frame", o.grasp_frame);
  if (n["grasp_xyz_mm"]) o.grasp_xyz = ReadTriple(r, n["grasp_xyz_mm"], "grasp_xyz_mm", 1e-3);
  if (n["grasp_rpy_deg"]) o.grasp_rpy = ReadTriple(r, n["grasp_rpy_deg"], "grasp_rpy_deg", kDegToRad);
  o.com_distance = r.Number(n, "com_distance_mm", 0.0, kNonNegative) * 1e-3;
  o.material = r.Text(n, "material", "");
  return o;
}

}  // namespace

const std::vector<std::string>& SidecarMaterialKeys() {
  static const std::vector<std::string> kKeys = {
      "lateral_friction",          "spinning_friction_m",       "rolling_friction_m",
      "restitution",               "contact_stiffness_n_per_m", "contact_damping_n_s_per_m",
      "patch_length_mm",           "patch_width_mm",            "deformable"};
  return kKeys;
}

std::string ContactSidecarPath(const std::string& urdf_file) {
  std::filesystem::path p(urdf_file);
  p.replace_extension(".contact.yaml");
  return p.string();
}

ContactSidecar LoadContactSidecar(const std::string& file) {
  const YAML::Node root = LoadYamlMap(file, "contact sidecar", "see assets/README.md");
  const YamlReader r(file, "see assets/README.md");
  r.CheckMap(root, "sidecar", {"format", "links", "object"});
  const std::string format = r.Text(root, "format", "");
  if (format != kFormat)
    r.Fail(root["format"], "format", "unsupported format '" + format + "'", std::string("expected ") + kFormat);

  ContactSidecar out;
  if (const YAML::Node links = root["links"]) {
    if (!links.IsMap()) r.Fail(links, "links", "expected a map", "link name -> material");
    for (const auto& kv : links) {
      out.links[kv.first.Scalar()] = ReadMaterial(r, kv.first.Scalar(), kv.second);
      out.link_keys[kv.first.Scalar()] = KeysOf(kv.second);
    }
  }
  if (const YAML::Node object = root["object"]) {
    out.object = ReadObject(r, object);
    out.object_keys = KeysOf(object);
  }
  return out;
}

}  // namespace slip

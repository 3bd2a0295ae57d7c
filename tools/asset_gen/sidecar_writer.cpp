#include "tools/asset_gen/sidecar_writer.h"

#include "tools/asset_gen/number_format.h"

namespace slip::asset_gen {
namespace {

const char* Bool(bool b) { return b ? "true" : "false"; }

// yaml double-quoted scalar
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string WriteSidecar(const Sidecar& sidecar) {
  std::string out;
  for (const std::string& line : sidecar.header_comment) out += "# " + line + "\n";
  out += "format: slipsim-contact-1\n";
  out += "links:\n";
  for (const auto& [name, m] : sidecar.links) {
    out += "  " + name + ":\n";
    out += "    lateral_friction: " + Fixed(m.lateral_friction, 2) + "\n";
    out += "    spinning_friction_m: " + Fixed(m.spinning_friction_m, 6) + "\n";
    out += "    rolling_friction_m: " + Fixed(m.rolling_friction_m, 6) + "\n";
    out += "    restitution: " + Fixed(m.restitution, 2) + "\n";
    out += "    contact_stiffness_n_per_m: " + Fixed(m.contact_stiffness_n_per_m, 1) + "\n";
    out += "    contact_damping_n_s_per_m: " + Fixed(m.contact_damping_n_s_per_m, 1) + "\n";
    out += "    patch_length_mm: " + Fixed(m.patch_length_mm, 1) + "\n";
    out += "    patch_width_mm: " + Fixed(m.patch_width_mm, 1) + "\n";
    out += std::string("    deformable: ") + Bool(m.deformable) + "\n";
    if (m.rubber_kinetic_ratio) {
      out += "    rubber:\n";
      out += "      kinetic_ratio: " + Fixed(*m.rubber_kinetic_ratio, 3) + "\n";
      out += "      rate_strengthening: " + Fixed(m.rubber_rate_strengthening, 3) + "\n";
      out += "      reference_slip_speed_mm_s: " + Fixed(m.rubber_reference_slip_speed_mm_s, 3) + "\n";
    }
  }
  if (sidecar.object) {
    const SidecarObject& o = *sidecar.object;
    out += "object:\n";
    out += "  id: " + o.id + "\n";
    out += "  description: " + Quoted(o.description) + "\n";
    out += "  paper_object: " + std::to_string(o.paper_object) + "\n";
    out += "  mass_kg: " + Fixed(o.mass_kg, 3) + "\n";
    out += "  surface_radius_mm: " + Fixed(o.surface_radius_mm, 1) + "\n";
    out += std::string("  deformable: ") + Bool(o.deformable) + "\n";
    out += "  grasp_frame: " + o.grasp_frame + "\n";
    out += "  com_distance_mm: " + Fixed(o.com_distance_mm, 1) + "\n";
    if (!o.material.empty()) out += "  material: " + o.material + "\n";
  }
  return out;
}

}  // namespace slip::asset_gen

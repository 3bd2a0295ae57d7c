#include "tools/slipsim/object_template_command.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "engine/core/config_error.h"
#include "engine/core/pivot_model.h"
#include "engine/sim/object_defaults.h"
#include "engine/sim/robot_model.h"
#include "slip_build_info.h"
#include "tools/slipsim/object_options.h"

namespace slip::cli {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// the sidecar's units at the precision the object defaults round to (so values read back exactly)
double Round(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }
std::string Mm(double metres) { return fmt::format("{}", Round(metres * 1e3, 1e3) + 0.0); }

// `key: value` padded so that the comments line up
std::string Line(int indent, const std::string& key, const std::string& value, const std::string& comment) {
  return fmt::format("{:<38} # {}\n", std::string(static_cast<size_t>(indent), ' ') + key + ": " + value, comment);
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string ObjectSidecarText(const RobotModel& m) {
  const ObjectInfo& o = *m.object;
  const LinkModel& body = m.links[m.root];
  const ContactMaterial& mat = body.material;
  const bool derived_spin = mat.patch_length > 0.0 && mat.patch_width > 0.0 &&
                            mat.spinning_friction == mat.lateral_friction * RectangleMeanRadius(mat.patch_width, mat.patch_length);
  const std::string stem = std::filesystem::path(m.source_file).filename().string();
  std::string t;
  t += fmt::format("# Contact sidecar of {}, written by `slipsim object-template` (slipsim {}) with the values\n", stem,
                   SLIP_VERSION);
  t += "# the simulator used for it: those an earlier sidecar gave, the rest from the material preset named\n";
  t += "# below and from the geometry. Edit any value; a key you delete is inferred again (README: \"Bring\n";
  t += "# your own object\"). Units are in the key names and comments; the grasp pose is in the body link.\n";
  t += "format: slipsim-contact-1\n";
  t += "links:\n";
  t += Line(2, body.name, "", "the body link: its contact material against the gripper's silicone pads");
  t += Line(4, "lateral_friction", fmt::format("{}", mat.lateral_friction), "Coulomb coefficient [-] (x the pad's 1.0)");
  t += derived_spin ? Line(4, "spinning_friction_m", "0",
                           fmt::format("torsion length [m]; 0 = from the patch, mu * r_mean = {:.6f} m",
                                       mat.spinning_friction))
                    : Line(4, "spinning_friction_m", fmt::format("{}", mat.spinning_friction), "torsion length [m]");
  t += Line(4, "rolling_friction_m", fmt::format("{}", mat.rolling_friction), "rolling friction length [m]");
  t += Line(4, "restitution", fmt::format("{}", mat.restitution), "bounce [-]");
  t += Line(4, "contact_stiffness_n_per_m", fmt::format("{}", mat.contact_stiffness), "[N/m]; 0 = rigid (the pads give)");
  t += Line(4, "contact_damping_n_s_per_m", fmt::format("{}", mat.contact_damping), "[N s/m], with the stiffness");
  t += Line(4, "patch_length_mm", fmt::format("{}", Round(mat.patch_length * 1e3, 100.0)),
            "contact patch along the long axis [mm]");
  t += Line(4, "patch_width_mm", fmt::format("{}", Round(mat.patch_width * 1e3, 100.0)), "across it [mm]");
  t += Line(4, "deformable", mat.deformable ? "true" : "false", "soft surface (foam, cloth, squeezable tube)");
  t += "object:\n";
  t += Line(2, "id", Quoted(o.id), "name in reports");
  t += Line(2, "description", Quoted(o.description), "what the object is");
  t += Line(2, "material", o.material, "preset for keys left out: " + MaterialPresetNames());
  t += Line(2, "mass_kg", fmt::format("{}", o.mass), "[kg], for information (the URDF <inertial> is used)");
  t += Line(2, "surface_radius_mm", Mm(o.surface_radius),
            fmt::format("half the width across the grasp axis [mm] (measured: {:.3f} mm wide)", o.width * 1e3));
  t += Line(2, "deformable", o.deformable ? "true" : "false", "soft object (the pads sink in)");
  const bool urdf_frame = m.FindLink(o.grasp_frame) >= 0 && !o.grasp_xyz;
  if (urdf_frame) {
    t += Line(2, "grasp_frame", o.grasp_frame, "URDF link: x = grasp axis through both pads, z = long axis toward the COM");
  } else {
    const auto& p = *o.grasp_xyz;
    const auto& r = *o.grasp_rpy;
    if (!o.grasp_note.empty()) t += "  # the grasp: " + o.grasp_note + "\n";
    t += Line(2, "grasp_xyz_mm", fmt::format("[{}, {}, {}]", Mm(p[0]), Mm(p[1]), Mm(p[2])),
              "grasp frame origin in link '" + body.name + "' [mm], between the pads");
    t += Line(2, "grasp_rpy_deg",
              fmt::format("[{}, {}, {}]", Round(r[0] / kDegToRad, 1e6) + 0.0, Round(r[1] / kDegToRad, 1e6) + 0.0,
                          Round(r[2] / kDegToRad, 1e6) + 0.0),
              "its roll, pitch, yaw [deg]: x = grasp axis, z = long axis toward the COM");
  }
  t += Line(2, "com_distance_mm", fmt::format("{:.3f}", o.com_distance * 1e3), "COM from the grasp axis [mm], for information");
  return t;
}

void AddObjectTemplateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("object-template",
                                 "Write the contact sidecar slipsim infers for an object URDF (next to it), to edit");
  auto file = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "Object URDF (a single rigid body)")->required();
  cmd->add_flag("--force", *force, "Overwrite an existing sidecar (its values are kept, the missing ones added)");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([file, force] {
    const auto model = LoadObjectUrdf(*file);
    const std::string out = ContactSidecarPath(*file);
    std::error_code ec;
    if (std::filesystem::exists(out, ec) && !*force)
      ThrowConfigError({out, 0, "", ""}, "exists, not overwritten", "edit it, or pass --force to rewrite it");
    const std::string text = ObjectSidecarText(*model);
    std::ofstream f(out, std::ios::binary);
    f << text;
    if (!f) ThrowConfigError({out, 0, "", ""}, "cannot write the file", "check the folder's permissions");
    fmt::print("wrote {}\n", out);
  });
}

}  // namespace slip::cli

#include "tools/slipsim/object_options.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "engine/sim/object_defaults.h"
#include "engine/sim/palm_clearance.h"
#include "engine/sim/robot_model.h"

namespace slip::cli {

void AddObjectDefaultsOptions(CLI::App* cmd) {
  std::vector<std::string> names;
  for (const MaterialPreset& p : MaterialPresets()) names.push_back(p.name);
  cmd->add_option_function<std::string>(
         "--material",
         [](const std::string& name) {
           ObjectDefaults d = ProcessObjectDefaults();
           d.material = name;
           SetProcessObjectDefaults(d);
         },
         "Contact material of an object URDF whose sidecar gives none: " + MaterialPresetNames() +
             " (default " + ObjectDefaults{}.material + ")")
      ->check(CLI::IsMember(names));
  cmd->add_option_function<double>(
         "--grasp-offset-mm",
         [](double mm) {
           ObjectDefaults d = ProcessObjectDefaults();
           d.grasp_offset = mm * 1e-3;
           SetProcessObjectDefaults(d);
         },
         fmt::format("Where an object URDF without a grasp frame is grasped: this far below its centre of mass "
                     "along its longest principal axis [mm], as given (default {:g}, moved farther from the centre "
                     "of mass until the part beyond the grasp axis clears the gripper's palm, {:g} mm behind the "
                     "pads, by {:g} mm as the object turns)",
                     kDefaultGraspOffset * 1e3, BundledGripperPalmDistance() * 1e3, kPalmMargin * 1e3))
      ->check(CLI::Range(-500.0, 500.0));
}

void NoteInferredObject(const std::string& urdf) {
  const auto model = LoadObjectUrdf(urdf);
  const std::vector<std::string> values = InferredValues(*model);
  if (values.empty()) return;
  const std::string sidecar = ContactSidecarPath(urdf);
  std::error_code ec;
  std::string text;
  for (const std::string& v : values) text += (text.empty() ? "" : "; ") + v;
  fmt::print(stderr, "note: {}: {}, inferred: {} (`slipsim object-template {}` writes them into a sidecar to edit)\n",
             urdf, std::filesystem::exists(sidecar, ec) ? "not in its contact sidecar" : "no contact sidecar", text, urdf);
}

}  // namespace slip::cli

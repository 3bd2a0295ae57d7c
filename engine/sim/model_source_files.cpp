#include "engine/sim/model_source_files.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "engine/sim/contact_sidecar.h"
#include "engine/sim/object_defaults.h"
#include "engine/sim/urdf_loader.h"

namespace slip {

std::vector<std::string> ModelSourceFiles(const std::string& urdf_file) {
  UrdfLoadOptions options;
  options.load_meshes = false;  // the paths are resolved either way; their bytes are digested, not parsed
  options.load_contact_sidecar = false;
  const std::shared_ptr<const RobotModel> model = LoadUrdf(urdf_file, options);
  std::vector<std::string> files{urdf_file};
  const std::string sidecar = ContactSidecarPath(urdf_file);
  if (std::filesystem::exists(sidecar)) files.push_back(sidecar);
  std::vector<std::string> meshes;
  for (const LinkModel& link : model->links)
    for (const auto* shapes : {&link.visuals, &link.collisions})
      for (const Shape& s : *shapes)
        if (s.geometry.type == GeometryType::kMesh) meshes.push_back(s.geometry.mesh_file);
  std::sort(meshes.begin(), meshes.end());
  meshes.erase(std::unique(meshes.begin(), meshes.end()), meshes.end());
  files.insert(files.end(), meshes.begin(), meshes.end());
  return files;
}

std::vector<std::string> SlipRigSourceFiles(const SlipRigConfig& config, const std::vector<std::string>& object_urdfs) {
  const SlipRigConfig rig = WithDefaultRobots(config);
  std::vector<std::string> urdfs{rig.arm_urdf, rig.gripper_urdf};
  urdfs.insert(urdfs.end(), object_urdfs.begin(), object_urdfs.end());
  std::vector<std::string> files;
  for (const std::string& urdf : urdfs) {
    const std::vector<std::string> more = ModelSourceFiles(urdf);
    files.insert(files.end(), more.begin(), more.end());
  }
  return files;
}

std::string ProcessObjectDefaultsText() {
  const ObjectDefaults d = ProcessObjectDefaults();
  return fmt::format("material={} grasp_offset_m={}", d.material,
                     d.grasp_offset ? fmt::format("{:.17g}", *d.grasp_offset) : std::string("auto"));
}

}  // namespace slip

#include "tools/slipsim/objects_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/sim/urdf_loader.h"
#include "slip_build_info.h"

namespace slip::cli {

std::vector<std::string> BundledObjectUrdfs() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  const fs::path dir = fs::path(SLIP_SOURCE_DIR) / "assets" / "objects";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path urdf = entry.path() / (entry.path().filename().string() + ".urdf");
    if (fs::is_regular_file(urdf, ec)) out.push_back(urdf.string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void AddObjectsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("objects", "List the bundled objects (the paper's Table I)");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->callback([json] {
    nlohmann::json list = nlohmann::json::array();
    if (!*json)
      fmt::print("{:<10} {:>5} {:>8} {:>10} {:>10}  {}\n", "id", "paper", "mass g", "radius mm", "deformable",
                 "description");
    for (const std::string& file : BundledObjectUrdfs()) {
      const auto m = LoadUrdf(file);
      const ObjectInfo info = m->object.value_or(ObjectInfo{});
      if (*json) {
        list.push_back({{"id", info.id}, {"paper_object", info.paper_object}, {"mass_kg", m->TotalMass()},
                        {"surface_radius_m", info.surface_radius}, {"deformable", info.deformable},
                        {"description", info.description}, {"urdf", file}});
      } else {
        fmt::print("{:<10} {:>5} {:>8.1f} {:>10.1f} {:>10}  {}\n", info.id, info.paper_object, m->TotalMass() * 1e3,
                   info.surface_radius * 1e3, info.deformable ? "yes" : "no", info.description);
      }
    }
    if (*json) std::cout << list.dump(2) << "\n";
  });
}

}  // namespace slip::cli

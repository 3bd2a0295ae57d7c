#include "tools/slipsim/randomize_objects_command.h"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/dpm/domain_randomization.h"
#include "engine/dpm/randomized_objects.h"

namespace slip::cli {

void AddRandomizeObjectsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("randomize-objects",
                                 "Write a pool of generated objects drawn from a randomization spec (URDF, meshes, "
                                 "sidecar each) and print their URDFs");
  struct Options {
    std::string spec, out;
    int count = 0;  // 0: the spec's pool_size
    uint64_t seed = 1;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--spec", o->spec, "Randomization spec (YAML, README \"Domain randomization\")")->required();
  cmd->add_option("--out", o->out, "Folder to write the objects into (one subfolder each)")->required();
  cmd->add_option("--count", o->count, "Objects to generate (default: the spec's pool_size)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "Pool seed: object k draws from (seed, k)");
  cmd->add_flag("--json", o->json, "Print JSON (every drawn value) instead of one URDF per line");
  cmd->callback([o] {
    DomainRandomization spec = ReadDomainRandomization(o->spec);
    if (o->count > 0) spec.pool_size = o->count;
    const std::vector<GeneratedObject> pool = GenerateObjectPool(spec, o->seed, o->out);
    if (!o->json) {
      for (const GeneratedObject& g : pool) fmt::print("{}\n", g.urdf);
      return;
    }
    nlohmann::json list = nlohmann::json::array();
    for (const GeneratedObject& g : pool) {
      nlohmann::json draws(g.Draws());
      list.push_back({{"name", g.name}, {"urdf", g.urdf}, {"shape", g.shape}, {"material", g.material},
                      {"draws", draws}});
    }
    std::cout << list.dump(2) << "\n";
  });
}

}  // namespace slip::cli

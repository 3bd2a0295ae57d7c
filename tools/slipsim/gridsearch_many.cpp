#include "tools/slipsim/gridsearch_many.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "engine/core/config_error.h"
#include "engine/scale/block_stage.h"
#include "engine/scale/file_digest.h"
#include "engine/sim/model_source_files.h"
#include "engine/sim/slip_rig.h"
#include "slip_build_info.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/progress_line.h"
#include "tools/slipsim/sharded_options.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

nlohmann::json GridSearchJson(const std::string& urdf, const GridSearchResult& g, double dt) {
  nlohmann::json angles = nlohmann::json::array();
  for (double a : g.max_angle_per_unit) angles.push_back(a * kRadToDeg);
  auto or_null = [](double v) { return v < 0 ? nlohmann::json(nullptr) : nlohmann::json(v); };
  return {{"object", urdf},
          {"opening_units", g.opening_units < 0 ? nlohmann::json(nullptr) : nlohmann::json(g.opening_units)},
          {"time_to_90_s", or_null(g.time_to_90)},
          {"time_to_180_s", or_null(g.time_to_180)},
          {"max_angle_deg_per_unit", angles},
          {"dt_ms", dt * 1e3}};
}

void PrintGridSearch(const nlohmann::json& g) {
  const std::string object = g.at("object").get<std::string>();
  if (g.at("opening_units").is_null()) {
    fmt::print("{}: no opening in 0..15 slips past 90 deg within 7 s\n", object);
    return;
  }
  auto seconds = [](const nlohmann::json& v) { return v.is_null() ? std::string("never") : fmt::format("{:.2f} s", v.get<double>()); };
  fmt::print("{}: opening {} units, time to 90 deg {}, to 180 deg {} (at a {:g} ms step)\n", object,
             g.at("opening_units").get<int>(), seconds(g.at("time_to_90_s")), seconds(g.at("time_to_180_s")),
             g.at("dt_ms").get<double>());
}

std::vector<std::string> ReadObjectList(const std::string& spec) {
  std::vector<std::string> out;
  auto add = [&](std::string item) {
    while (!item.empty() && (item.back() == ' ' || item.back() == '\r')) item.pop_back();
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    if (!item.empty() && item.front() != '#') out.push_back(item);
  };
  if (!spec.empty() && spec.front() == '@') {
    std::ifstream in(spec.substr(1));
    if (!in) throw ConfigError(spec.substr(1) + ": cannot read the object list");
    for (std::string line; std::getline(in, line);) add(line);
  } else {
    size_t start = 0;
    for (size_t comma; (comma = spec.find(',', start)) != std::string::npos; start = comma + 1)
      add(spec.substr(start, comma - start));
    add(spec.substr(start));
  }
  if (out.empty()) throw ConfigError("--objects '" + spec + "': no objects named");
  return out;
}

void RunManyGridSearches(const std::vector<std::string>& objects, uint64_t seed, double dt, int jobs,
                         const std::string& out, const scale::ShardedRunOptions& run, bool json) {
  scale::ProcessGroup& group = scale::ProcessGroup::World();
  std::vector<std::string> urdfs;
  nlohmann::json fingerprint_objects = nlohmann::json::array();
  for (const std::string& o : objects) {
    urdfs.push_back(ResolveObjectUrdf(o));  // unknown ids and missing files: now
    fingerprint_objects.push_back({{"urdf", urdfs.back()}, {"files_digest", scale::FilesDigest(ModelSourceFiles(urdfs.back()))}});
  }
  if (out.empty() && (group.size() > 1 || scale::ModeOf(run) != scale::BlockMode::kFresh))
    throw ConfigError("gridsearch --objects under mpirun or with --resume/--blocks/--merge: give --out FILE.json");
  std::unique_ptr<scale::BlockDirectory> dir;
  const int block_size = run.block_size > 0 ? run.block_size : 1;
  const scale::BlockPlan plan(static_cast<int>(urdfs.size()), block_size);
  scale::StageOptions stage;
  stage.threads = scale::ThreadsPerProcess(jobs);
  if (!out.empty()) {
    CheckOutputWritable(out);
    dir = std::make_unique<scale::BlockDirectory>(
        group, scale::BlockDirFor(run, out),
        nlohmann::json{{"command", "gridsearch"}, {"version", SLIP_VERSION}, {"seed", seed}, {"dt_ms", dt * 1e3},
                       {"objects", fingerprint_objects},
                       {"robot_files_digest", scale::FilesDigest(SlipRigSourceFiles(SlipRigConfig{}, {}))},
                       {"object_defaults", ProcessObjectDefaultsText()},
                       {"block_size", block_size}},
        scale::ModeOf(run));
    if (!run.blocks.empty()) stage.selected = scale::ParseBlockSelection(run.blocks, plan.blocks(), "--blocks");
  }
  ProgressLine progress(PrintsSummary() && !json);
  if (PrintsSummary()) stage.progress = [&](int done, int total) { progress.Update("gridsearch", done, total); };
  const std::vector<nlohmann::json> results = scale::RunJsonStage(group, dir.get(), "gridsearch", plan, stage, [&](int i) {
    SlipRigConfig rig;
    rig.object_urdf = urdfs[static_cast<size_t>(i)];
    rig.seed = seed;
    rig.world.dt = dt;
    return GridSearchJson(rig.object_urdf, GridSearchOpening(rig), dt);
  });
  progress.Finish();
  if (!PrintsSummary()) return;
  if (stage.selected) {
    fmt::print("the selected blocks of {} are computed (merge them with --merge)\n", dir->dir());
    return;
  }
  if (!out.empty()) {
    const std::string temp = dir->TempPath(out);
    {
      std::ofstream f(temp);
      f << nlohmann::json(results).dump(1) << "\n";
      if (!f) throw ConfigError(temp + ": cannot write");
    }
    dir->Commit(temp, out);
    if (!run.keep_blocks) dir->Remove();
  }
  if (json) {
    std::cout << nlohmann::json(results).dump(1) << "\n";
  } else {
    for (const nlohmann::json& r : results) PrintGridSearch(r);
  }
}

}  // namespace slip::cli

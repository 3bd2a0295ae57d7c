#include "tools/slipsim/collect_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/config_error.h"
#include "engine/dpm/dpm_collect.h"
#include "engine/dpm/dpm_dataset_file.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/progress_line.h"

namespace slip::cli {
namespace {

struct CollectOptions {
  std::string out;
  int demos = 200;
  std::string objects = "train_a,train_b";
  uint64_t seed = 1;
  int jobs = 0;
  std::string open;
  bool json = false;
  bool quiet = false;
  DpmCollectConfig defaults;
  double offset_mm = defaults.grasp_offset_range * 1e3;
  double tilt_deg = defaults.tilt_range * 180.0 / M_PI;
  double friction_pct = defaults.friction_range * 100.0;
  double spread = defaults.baseline_spread;
};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

void RunCollect(const CollectOptions& o) {
  DpmCollectConfig c;
  c.demos = o.demos;
  c.objects = SplitList(o.objects);
  c.seed = o.seed;
  c.jobs = o.jobs;
  c.grasp_offset_range = o.offset_mm * 1e-3;
  c.tilt_range = o.tilt_deg * M_PI / 180.0;
  c.friction_range = o.friction_pct / 100.0;
  c.baseline_spread = o.spread;
  for (const std::string& spec : SplitList(o.open)) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos) throw ConfigError("--open " + spec + ": expected OBJECT=UNITS");
    try {
      c.openings[spec.substr(0, eq)] = std::stoi(spec.substr(eq + 1));
    } catch (const std::exception&) {
      throw ConfigError("--open " + spec + ": UNITS is not a number");
    }
  }
  // fail before minutes of simulation if the file cannot be written
  if (!std::ofstream(o.out, std::ios::app)) throw ConfigError(o.out + ": cannot create the file (does the folder exist?)");
  const auto t0 = std::chrono::steady_clock::now();
  ProgressLine bar(!o.quiet);
  std::string phase;
  const DpmCollectResult r = CollectDemonstrations(c, [&](const std::string& p, int done, int total) {
    if (p != phase && !phase.empty()) bar.Finish();
    phase = p;
    bar.Update(p, done, total);
  });
  bar.Finish();
  DpmDataset ds;
  ds.collect_seed = c.seed;
  ds.demos = r.demos;
  WriteDpmDataset(o.out, ds);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  size_t frames = 0;
  int reached = 0;
  for (const DpmDemonstration& d : r.demos) {
    frames += d.time.size();
    reached += d.time_to_180 >= 0.0;
  }
  if (o.json) {
    nlohmann::json j{{"out", o.out}, {"demos", r.demos.size()}, {"skipped", r.skipped}, {"frames", frames},
                     {"reached_180", reached}, {"openings_units", r.openings}, {"seed", c.seed},
                     {"wall_s", wall}};
    std::cout << j.dump(1) << "\n";
  } else {
    for (const auto& [obj, n] : r.openings) fmt::print("opening {}: {} units\n", obj, n);
    fmt::print("{} demonstrations ({} frames, {} past 180 deg, {} skipped) -> {} in {:.1f} s\n", r.demos.size(),
               frames, reached, r.skipped, o.out, wall);
  }
  if (r.skipped > 0) fmt::print(stderr, "warning: {} demonstrations failed physically and were left out\n", r.skipped);
}

}  // namespace

void AddCollectCommand(CLI::App& app) {
  auto o = std::make_shared<CollectOptions>();
  auto* cmd = app.add_subcommand("collect", "Record slip demonstrations (tactile frames + angles) into an HDF5 dataset");
  cmd->add_option("--out", o->out, "Dataset file to write (.h5)")->required();
  cmd->add_option("--demos", o->demos, "Demonstrations in all, objects taken in turn")->check(CLI::Range(1, 100000));
  cmd->add_option("--objects", o->objects, "Comma-separated object ids or URDFs");
  cmd->add_option("--seed", o->seed, "Collect seed (each demo's seed derives from it and its index)");
  cmd->add_option("--jobs", o->jobs, "Worker threads (0 = all cores); the file does not depend on it")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--open", o->open, "OBJECT=UNITS[,OBJECT=UNITS]: these openings instead of the grid search");
  cmd->add_option("--vary-grasp-mm", o->offset_mm, "Grasp position along the object, uniform +- [mm]")
      ->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--vary-tilt-deg", o->tilt_deg, "Initial in-hand angle, uniform +- [deg]")->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--vary-friction-pct", o->friction_pct, "Object friction, uniform +- [%]")
      ->check(CLI::Range(0.0, 30.0));
  cmd->add_option("--baseline-spread", o->spread, "Per-taxel baseline sigma of each demo's sensor [counts]")
      ->check(CLI::Range(0.0, 200.0));
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] { RunCollect(*o); });
}

}  // namespace slip::cli

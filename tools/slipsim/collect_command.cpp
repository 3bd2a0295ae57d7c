#include "tools/slipsim/collect_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "controllers/common/free_slip_controller.h"
#include "engine/core/config_error.h"
#include "engine/dpm/dpm_collect.h"
#include "engine/dpm/dpm_dataset_file.h"
#include "engine/dpm/dpm_sharded_collect.h"
#include "engine/dpm/domain_randomization.h"
#include "engine/dpm/randomized_demo_factory.h"
#include "engine/dpm/shared_object_pool.h"
#include "engine/scale/file_digest.h"
#include "engine/scale/process_group.h"
#include "engine/sim/slip_rig.h"
#include "tools/slipsim/bridge_command.h"
#include "tools/slipsim/label_stream.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/progress_line.h"
#include "tools/slipsim/sharded_options.h"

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
  double max_seconds = defaults.max_seconds;
  double rest_seconds = defaults.rest_seconds;
  scale::ShardedRunOptions run;  // processes, blocks, resume
  std::string randomize;     // a domain-randomization spec: generated objects, drawn settings
  std::string pool_dir;      // where its objects go ("" = OUT.objects)
  BridgeOptions robot;       // --robot-ip set: on the real robot through the bridge
  std::string labels;        // its label stream: a CSV per demo ("%d" = the demo's index)
};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// the set-ups on the real robot: the bridge's robot, the free slip at the given opening, the
// recorded label stream of each demo
DpmDemoFactory RobotDemoFactory(const CollectOptions& o, const DpmCollectConfig& c) {
  if (!o.robot.allow_motion)
    throw ConfigError("collect on the robot (--robot-ip) grasps and turns the wrist: add --allow-motion");
  if (o.labels.empty()) throw ConfigError("collect on the robot needs --labels FILE.csv (t_s,angle_deg; %d = demo index)");
  if (c.objects.size() != 1 || c.openings.count(c.objects[0]) == 0)
    throw ConfigError("collect on the robot: name the one object held (--objects NAME) and its opening (--open NAME=UNITS)");
  const std::string object = c.objects[0];
  const int opening = c.openings.at(object);
  SlipRigConfig rig;
  rig.object_urdf = ResolveObjectUrdf(object);
  hw::HardwareRobotConfig robot;
  robot.description = DescribeSlipRig(rig);  // the arm's and gripper's URDFs, as the simulator's
  robot.description.tick_rate_hz = 100.0;
  robot.allow_motion = true;
  robot.duration = 10.0 + c.max_seconds;     // the grasp procedure, then the recording's own end
  robot.baseline_frames = c.baseline_frames;
  robot.tactile_grace = o.robot.tactile_grace_ms * 1e-3;
  robot.stale_arm_cycles = o.robot.stale_arm_cycles;
  robot.limits.workspace_half_extent = o.robot.workspace_m;
  robot.limits.max_tool_rotation = o.robot.max_tool_rotation_deg * M_PI / 180.0;
  for (int i = 0; i < c.demos; ++i) CsvLabelStream check(LabelFileForDemo(o.labels, i));  // bad files: now
  return [o, c, robot, object, opening](int index) {
    DpmDemoSetup setup;
    setup.robot = MakeHardwareRobot(o.robot, robot);
    FreeSlipConfig free;
    free.grasp.open_units = opening;
    free.grasp.slope = c.slope;
    setup.controller = std::make_unique<FreeSlipController>(free);
    setup.labels = std::make_unique<CsvLabelStream>(LabelFileForDemo(o.labels, index));
    setup.info.object = object;
    setup.info.opening_units = opening;
    return setup;
  };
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
  c.max_seconds = o.max_seconds;
  c.rest_seconds = o.rest_seconds;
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
  CheckOutputWritable(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  ProgressLine bar(!o.quiet && PrintsSummary());
  std::string phase;
  const auto report = [&](const std::string& p, int done, int total) {
    if (p != phase && !phase.empty()) bar.Finish();
    phase = p;
    bar.Update(p, done, total);
  };
  DpmShardedCollectResult r;
  if (o.robot.robot_ip.empty() && !o.randomize.empty()) {
    // a generated pool (shared by every process), each demo's object and settings drawn
    const DomainRandomization spec = ReadDomainRandomization(o.randomize);
    const std::string pool_dir = o.pool_dir.empty() ? o.out + ".objects" : o.pool_dir;
    const std::vector<GeneratedObject> pool = PublishObjectPool(spec, c.seed, pool_dir);
    c.objects.clear();
    for (const GeneratedObject& g : pool) c.objects.push_back(g.urdf);
    c.drop_objects_that_never_slip = true;
    const nlohmann::json extra{{"randomize_digest", scale::FileDigest(o.randomize)}, {"pool_dir", pool_dir}};
    r = CollectDemonstrationsToFile(
        c, o.out, o.run, extra,
        [&](const std::map<std::string, int>& openings) { return RandomizedDemoFactory(c, spec, pool, openings); },
        report);
  } else if (o.robot.robot_ip.empty()) {
    r = CollectDemonstrationsToFile(c, o.out, o.run, nlohmann::json::object(), {}, report);
  } else {
    c.jobs = 1;  // one robot: one demonstration at a time, in this thread
    DpmCollectResult robot;
    try {
      robot = CollectDemonstrations(c, RobotDemoFactory(o, c), report);
    } catch (const hw::HardwareError& e) {
      bar.Finish();
      fmt::print(stderr, "collect: could not connect: {}\n", e.what());
      throw CLI::RuntimeError(kBridgeExitConnect);
    }
    DpmDataset ds;
    ds.collect_seed = c.seed;
    ds.demos = robot.demos;
    WriteDpmDataset(o.out, ds);
    r.openings = c.openings;
    r.demos = static_cast<int>(robot.demos.size());
    r.skipped = robot.skipped;
    r.merged = true;
    for (const DpmDemonstration& d : robot.demos) {
      r.frames += d.frames();
      r.reached_180 += d.time_to_180 >= 0.0;
    }
  }
  bar.Finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const scale::ProcessGroup& group = scale::ProcessGroup::World();
  if (!PrintsSummary()) return;
  if (!r.merged) {  // a job-array task: its blocks only
    fmt::print("{} blocks of {} computed in {:.1f} s (merge them with --merge)\n", r.computed_blocks,
               scale::BlockDirFor(o.run, o.out), wall);
    return;
  }
  if (o.json) {
    nlohmann::json j{{"out", o.out}, {"demos", r.demos}, {"skipped", r.skipped}, {"frames", r.frames},
                     {"reached_180", r.reached_180}, {"openings_units", r.openings}, {"seed", c.seed},
                     {"processes", group.size()}, {"threads_per_process", scale::ThreadsPerProcess(o.jobs)},
                     {"wall_s", wall}};
    std::cout << j.dump(1) << "\n";
  } else {
    for (const auto& [obj, n] : r.openings) fmt::print("opening {}: {} units\n", obj, n);
    fmt::print("{} demonstrations ({} frames, {} past 180 deg, {} skipped) -> {} in {:.1f} s on {} process{}\n", r.demos,
               r.frames, r.reached_180, r.skipped, o.out, wall, group.size(), group.size() == 1 ? "" : "es");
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
  cmd->add_option("--jobs", o->jobs, "Worker threads per process (0 = the cores, shared among the processes on this machine); the file does not depend on it")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--open", o->open, "OBJECT=UNITS[,OBJECT=UNITS]: these openings instead of the grid search");
  cmd->add_option("--vary-grasp-mm", o->offset_mm, "Grasp position along the object, uniform +- [mm]")
      ->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--vary-tilt-deg", o->tilt_deg, "Initial in-hand angle, uniform +- [deg]")->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--vary-friction-pct", o->friction_pct, "Object friction, uniform +- [%]")
      ->check(CLI::Range(0.0, 30.0));
  cmd->add_option("--baseline-spread", o->spread, "Per-taxel baseline sigma of each demo's sensor [counts]")
      ->check(CLI::Range(0.0, 200.0));
  cmd->add_option("--max-seconds", o->max_seconds, "End a demonstration this long after the slope at the latest [s]")
      ->check(CLI::Range(0.5, 60.0))
      ->capture_default_str();
  cmd->add_option("--rest-seconds", o->rest_seconds,
                  "A demonstration that ends short of 180 deg keeps this much of the object at rest (-1: all) [s]")
      ->check(CLI::Range(-1.0, 60.0))
      ->capture_default_str();
  cmd->add_option("--randomize", o->randomize,
                  "Domain randomization: a spec (YAML, README \"Domain randomization\"); the demos draw generated "
                  "objects and their settings from it (--objects, --open and --vary-* do not apply)");
  cmd->add_option("--pool-dir", o->pool_dir, "With --randomize: the generated objects' folder (default: OUT.objects)");
  cmd->add_flag("--json", o->json, "Print a JSON summary");
  AddShardedRunOptions(cmd, o->run, kDpmDemosPerBlock);
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  AddObjectDefaultsOptions(cmd);
  // on the real robot, through the bridge (README "Running on the real robot")
  AddHardwareLinkOptions(cmd, o->robot);
  cmd->add_option("--labels", o->labels,
                  "With --robot-ip: the recorded angle stream per demo, a CSV of t_s,angle_deg (%d = the demo's index)");
  cmd->callback([o] { RunCollect(*o); });
}

}  // namespace slip::cli

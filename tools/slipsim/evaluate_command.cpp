#include "tools/slipsim/evaluate_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/scenario/calibration.h"
#include "engine/scenario/experiment_scene.h"
#include "engine/scenario/stop_evaluation.h"
#include "tools/slipsim/experiment_output.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/objects_command.h"
#include "tools/slipsim/progress_line.h"
#include "tools/slipsim/sharded_options.h"
#include "engine/scale/block_stage.h"
#include "engine/scale/file_digest.h"
#include "engine/sim/model_source_files.h"
#include "slip_build_info.h"

namespace slip::cli {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;

struct Options {
  std::string model;
  std::string objects = "all";
  int trials = 10;
  double target_deg = 90.0;
  std::string controller = "dpm_stopper";
  std::vector<std::string> params;
  int lookahead = -1;  // the dpm_stopper's l; -1 = the calibration file's (chosen by the sweep on the training objects)
  bool baselines = false;
  bool lookahead_sweep = false;
  int threads = 0;
  std::uint64_t seed = 1;
  double tilt_jitter_deg = 2.0;
  double settle_s = 1.0;
  double max_duration_s = 14.0;
  bool json = false;
  std::string out;                // the results as JSON (no timings: the same bytes for any processes)
  scale::ShardedRunOptions run;   // with --out: blocks, processes, resume
};

constexpr int kTrialsPerBlock = 16;

// a job-array task (--blocks) has computed its blocks of the trials: nothing to report
struct SelectedBlocksDone {};

// the batch's block stage: a file-name-safe word
std::string StageName(const std::string& what) {
  if (what == "openings") return "openings";
  if (what == "trials") return "trials";
  return "calibration";
}

// what decides the results' bytes
nlohmann::json EvaluateFingerprint(const Options& opt, const StopEvaluationConfig& config, int block_size) {
  nlohmann::json objects = nlohmann::json::array(), controllers = nlohmann::json::array();
  for (const StopObject& o : config.objects)
    objects.push_back({{"name", o.name}, {"urdf", o.urdf}, {"opening", o.opening},
                       {"files_digest", scale::FilesDigest(ModelSourceFiles(o.urdf))}});
  for (const StopController& c : config.controllers) controllers.push_back({{"label", c.label}, {"params", c.params}});
  return {{"command", "evaluate"}, {"version", SLIP_VERSION}, {"objects", objects}, {"controllers", controllers},
          {"robot_files_digest", scale::FilesDigest(SlipRigSourceFiles(SlipRigConfig{}, {}))},
          {"object_defaults", ProcessObjectDefaultsText()},
          {"model_digest", opt.model.empty() ? std::string() : scale::FileDigest(opt.model)},
          {"trials", config.trials}, {"seed", config.seed}, {"target_rad", config.target},
          {"tilt_jitter_rad", config.tilt_jitter}, {"settle_s", config.settle}, {"max_duration_s", config.max_duration},
          {"calibration", CalibrationFile()}, {"block_size", block_size}};
}

// --objects: all bundled ones, ids or URDF files; bundled objects at their measured opening, others
// grid-searched by the evaluation
std::vector<StopObject> SelectObjects(const std::string& spec) {
  std::vector<std::string> names;
  if (spec == "all") {
    for (const std::string& f : BundledObjectUrdfs()) names.push_back(std::filesystem::path(f).stem().string());
  } else {
    for (size_t start = 0; start <= spec.size();) {
      const size_t comma = spec.find(',', start);
      const std::string n = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (!n.empty()) names.push_back(n);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  if (names.empty()) throw ConfigError("--objects '" + spec + "': no objects named");
  std::vector<StopObject> out;
  for (const std::string& n : names) {
    StopObject o;
    o.urdf = ResolveObjectUrdf(n);  // throws ConfigError for an unknown id or a missing file
    const bool bundled = o.urdf != n;
    o.name = bundled ? n : std::filesystem::path(n).stem().string();
    if (!bundled) NoteInferredObject(o.urdf);
    // the opening: the calibration file's for bundled objects, the paper's grid search for a user's URDF
    if (const std::optional<int> calibrated = bundled ? BundledOpeningUnits(o.name) : std::nullopt) {
      o.opening = *calibrated;
      o.opening_source = "calibration";
    }
    out.push_back(o);
  }
  return out;
}

// --param lookahead=N replaces --lookahead and the calibration's
bool LookaheadParamGiven(const Options& opt) {
  return std::any_of(opt.params.begin(), opt.params.end(),
                     [](const std::string& p) { return p.rfind("lookahead=", 0) == 0; });
}

std::vector<StopController> Controllers(const Options& opt) {
  std::vector<StopController> out;
  auto with_params = [&](StopController c) {
    for (const std::string& p : opt.params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0) throw ConfigError("--param '" + p + "': expected key=value");
      c.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
    }
    return c;
  };
  if (!BuiltinControllers().Has(opt.controller))
    BuiltinControllers().Create(opt.controller, ControllerParams({}, "--controller"));  // throws, listing names
  StopController main{opt.controller, opt.controller, {}, opt.controller == "oracle_stopper"};
  if (opt.controller == "dpm_stopper") {
    if (opt.model.empty()) throw ConfigError("evaluate: the dpm_stopper needs --model MODEL.pt (from `slipsim train`)");
    main.params.emplace_back("model", opt.model);
    const int lookahead = opt.lookahead >= 0 ? opt.lookahead : ActiveCalibration().lookahead;
    if (!LookaheadParamGiven(opt) && !opt.lookahead_sweep) main.params.emplace_back("lookahead", std::to_string(lookahead));
  }
  if (opt.lookahead_sweep) {
    if (opt.controller != "dpm_stopper") throw ConfigError("--lookahead-sweep: only for --controller dpm_stopper");
    for (int l = 0; l < 20; ++l) {
      StopController c = main;
      c.label = fmt::format("dpm_stopper l={}", l);
      c.params.emplace_back("lookahead", std::to_string(l));
      out.push_back(with_params(c));
    }
  } else {
    out.push_back(with_params(main));
  }
  if (opt.baselines) {
    if (opt.controller != "oracle_stopper") out.push_back({"oracle_stopper", "oracle_stopper", {}, true});
    if (opt.controller != "timed_stopper") out.push_back({"timed_stopper", "timed_stopper", {}, false});
  }
  return out;
}

nlohmann::json StatsJson(const StopStats& s) {
  return {{"mean_offset_deg", s.mean * kRadToDeg}, {"std_offset_deg", s.std * kRadToDeg},
          {"mean_abs_offset_deg", s.mean_abs * kRadToDeg}, {"max_abs_offset_deg", s.max_abs * kRadToDeg},
          {"stopped", s.stopped}, {"failed", s.failed}, {"no_slip_trials_excluded", s.no_slip},
          {"missed_deadlines", DeadlinesJson(s.deadlines)}};
}

void Evaluate(const Options& opt) {
  if (opt.trials < 1) throw ConfigError("--trials: at least 1");
  StopEvaluationConfig config;
  config.controllers = Controllers(opt);
  config.objects = SelectObjects(opt.objects);
  config.trials = opt.trials;
  config.seed = opt.seed;
  config.target = opt.target_deg * kDegToRad;
  config.tilt_jitter = opt.tilt_jitter_deg * kDegToRad;
  config.settle = opt.settle_s;
  config.max_duration = opt.max_duration_s;
  config.threads = opt.threads;
  for (const StopObject& o : config.objects)
    if (o.opening < 0 && PrintsSummary()) std::cerr << "evaluate: grid search of the opening for " << o.name << "\n";
  // a live line on a terminal, plain rate-limited lines in a log (the callback runs under a lock)
  ProgressLine progress;
  std::string batch;
  const StopEvaluationProgress report = [&](const std::string& what, int done, int total) {
    if (!PrintsSummary()) return;
    if (!batch.empty() && what != batch) progress.Finish();
    batch = what;
    progress.Update("evaluate: " + what, done, total);
  };
  // with --out: every batch in blocks (OUT.blocks), spread over the MPI processes
  scale::ProcessGroup& group = scale::ProcessGroup::World();
  if (opt.out.empty() && group.size() > 1) throw ConfigError("evaluate under mpirun: give --out FILE.json");
  if (opt.out.empty() && scale::ModeOf(opt.run) != scale::BlockMode::kFresh)
    throw ConfigError("evaluate: --resume, --blocks and --merge need --out FILE.json");
  std::unique_ptr<scale::BlockDirectory> dir;
  StopBatchRunner runner;
  std::optional<std::vector<int>> selected;
  const int block_size = opt.run.block_size > 0 ? opt.run.block_size : kTrialsPerBlock;
  if (!opt.out.empty()) {
    CheckOutputWritable(opt.out);
    dir = std::make_unique<scale::BlockDirectory>(group, scale::BlockDirFor(opt.run, opt.out),
                                                  EvaluateFingerprint(opt, config, block_size), scale::ModeOf(opt.run));
    const int threads = scale::ThreadsPerProcess(opt.threads);
    config.threads = threads;
    runner = [&, threads](const std::string& what, int count, const std::function<nlohmann::json(int)>& job) {
      scale::StageOptions stage;
      stage.threads = threads;
      const std::string name = StageName(what);
      const scale::BlockPlan plan(count, name == "trials" ? block_size : 1);
      if (name == "trials" && !opt.run.blocks.empty())
        stage.selected = scale::ParseBlockSelection(opt.run.blocks, plan.blocks(), "--blocks");
      stage.progress = [&, what](int done, int total) { report(what, done, total); };
      std::vector<nlohmann::json> out = scale::RunJsonStage(group, dir.get(), name, plan, stage, job);
      if (stage.selected) throw SelectedBlocksDone{};
      return out;
    };
  }
  StopEvaluationResult result;
  try {
    result = EvaluateStopping(config, BuiltinControllers(), report, runner);
  } catch (const SelectedBlocksDone&) {
    progress.Finish();
    if (PrintsSummary()) fmt::print("the selected blocks of {} are computed (merge them with --merge)\n", dir->dir());
    return;
  }
  progress.Finish();
  const std::vector<StopController>& controllers = config.controllers;
  const std::vector<StopObject>& objects = result.objects;
  const std::vector<char>& slips = result.slips;
  const int n_c = static_cast<int>(controllers.size());
  const int threads = result.threads;
  const double wall = result.wall_seconds;

  // report: per object and controller, the offsets and their statistics
  nlohmann::json j_objects = nlohmann::json::array();
  const std::vector<std::vector<StopStats>>& stats = result.stats;
  for (size_t oi = 0; oi < objects.size(); ++oi) {
    const StopObject& o = objects[oi];
    nlohmann::json j_ctrl = nlohmann::json::array();
    for (int ci = 0; ci < n_c; ++ci) {
      const auto first = result.trials.begin() + static_cast<long>((oi * n_c + ci) * opt.trials);
      const std::vector<StopTrial> trials(first, first + opt.trials);
      nlohmann::json offsets = nlohmann::json::array(), stops = nlohmann::json::array();
      double run_wall = 0.0;
      for (const StopTrial& t : trials) {
        offsets.push_back(t.offset * kRadToDeg);
        stops.push_back(t.stop_time);
        run_wall += t.wall;
      }
      nlohmann::json jc = StatsJson(stats[oi][ci]);
      jc["controller"] = controllers[ci].label;
      nlohmann::json params = nlohmann::json::object();
      for (const auto& [k, v] : ControllerAsRun(controllers[ci], o).params) params[k] = v;
      jc["params"] = params;
      jc["oracle"] = controllers[ci].oracle;
      if (controllers[ci].oracle) jc["oracle_notice"] = kOracleNotice;
      jc["offsets_deg"] = offsets;
      jc["stop_times_from_slope_s"] = stops;
      jc["wall_time_s"] = run_wall;
      j_ctrl.push_back(jc);
    }
    j_objects.push_back({{"object", o.name}, {"urdf", o.urdf}, {"opening_units", o.opening},
                         {"opening_source", o.opening_source},
                         {"timed_close_after_s", o.close_after >= 0.0 ? nlohmann::json(o.close_after) : nullptr},
                         {"calibration_time_to_target_s", o.calibration_time_to_target},
                         {"trial_slips_without_stop", std::vector<bool>(slips.begin() + static_cast<long>(oi * opt.trials),
                                                                         slips.begin() + static_cast<long>((oi + 1) * opt.trials))},
                         {"controllers", j_ctrl}});
  }
  nlohmann::json summary = nlohmann::json::array();
  for (int ci = 0; ci < n_c; ++ci) {
    int within8 = 0, within5 = 0;
    for (size_t oi = 0; oi < objects.size(); ++oi) {
      within8 += stats[oi][ci].mean_abs <= 8.0 * kDegToRad ? 1 : 0;
      within5 += stats[oi][ci].mean_abs <= 5.0 * kDegToRad ? 1 : 0;
    }
    summary.push_back({{"controller", controllers[ci].label}, {"oracle", controllers[ci].oracle},
                       {"objects_mean_abs_offset_le_8_deg", within8}, {"objects_mean_abs_offset_le_5_deg", within5},
                       {"objects", objects.size()}});
  }
  nlohmann::json j{{"target_deg", opt.target_deg}, {"trials", opt.trials}, {"seed", opt.seed},
                   {"tilt_jitter_deg", opt.tilt_jitter_deg},
                   {"model", opt.model.empty() ? nlohmann::json(nullptr) : nlohmann::json(opt.model)},
                   {"calibration", CalibrationFile()},
                   {"objects", j_objects}, {"summary", summary}};
  if (!PrintsSummary()) return;
  if (!opt.out.empty()) {
    // the results alone: timings and missed deadlines depend on the machine, not on the run
    nlohmann::json results = j;
    for (nlohmann::json& o : results["objects"])
      for (nlohmann::json& c : o["controllers"]) {
        c.erase("wall_time_s");
        c.erase("missed_deadlines");
      }
    const std::string temp = dir->TempPath(opt.out);
    {
      std::ofstream f(temp);
      f << results.dump(2) << "\n";
      if (!f) throw ConfigError(temp + ": cannot write");
    }
    dir->Commit(temp, opt.out);
    if (!opt.run.keep_blocks) dir->Remove();
  }
  if (opt.json) {
    j["threads"] = threads;
    j["processes"] = group.size();
    j["wall_time_s"] = wall;
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const StopController& c : controllers)
    if (c.oracle) fmt::print("{}\n", kOracleNotice);
  fmt::print("stopping at {:.0f} deg, {} trials per object (seeds {}..{}, initial tilt +-{:.1f} deg), {:.1f} s wall on "
             "{} threads\n",
             opt.target_deg, opt.trials, opt.seed, opt.seed + opt.trials - 1, opt.tilt_jitter_deg, wall, threads);
  // which lookahead the learned stopper ran at, and where it came from
  if (opt.controller == "dpm_stopper" && !opt.lookahead_sweep)
    for (const auto& [k, v] : controllers.front().params)
      if (k == "lookahead") fmt::print("dpm_stopper at lookahead l = {}{}\n", v,
                                       opt.lookahead < 0 && !LookaheadParamGiven(opt)
                                           ? " (the calibrated l, " + CalibrationFile() + ")"
                                           : "");
  fmt::print("{:<10} {:>4} {:<22} {:>9} {:>8} {:>9} {:>9} {:>8}\n", "object", "open", "controller", "mean[deg]",
             "std", "mean|.|", "max|.|", "stopped");
  for (size_t oi = 0; oi < objects.size(); ++oi)
    for (int ci = 0; ci < n_c; ++ci) {
      const StopStats& s = stats[oi][ci];
      std::string label = controllers[ci].label + (controllers[ci].oracle ? " (ORACLE)" : "");
      if (controllers[ci].name == "timed_stopper") label += fmt::format(" t={:.2f}s", objects[oi].close_after);
      fmt::print("{:<10} {:>4} {:<22} {:>+9.2f} {:>8.2f} {:>9.2f} {:>9.2f} {:>5}/{}{}{}\n", objects[oi].name,
                 objects[oi].opening, label, s.mean * kRadToDeg, s.std * kRadToDeg, s.mean_abs * kRadToDeg,
                 s.max_abs * kRadToDeg, s.stopped, opt.trials - s.no_slip, s.failed ? fmt::format(" ({} failed)", s.failed) : "",
                 s.no_slip ? fmt::format(" ({} without slip left out)", s.no_slip) : "");
    }
  for (const auto& s : summary)
    fmt::print("{}: mean |offset| <= 8 deg for {} of {} objects, <= 5 deg for {}\n", s["controller"].get<std::string>(),
               s["objects_mean_abs_offset_le_8_deg"].get<int>(), objects.size(),
               s["objects_mean_abs_offset_le_5_deg"].get<int>());
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "The stopping experiment: per object N seeded trials, final offsets "
                                             "(positive = overshoot), mean/std/max |offset|");
  auto o = std::make_shared<Options>();
  cmd->add_option("--model", o->model, "DPM model file (from `slipsim train`) for the dpm_stopper");
  cmd->add_option("--objects", o->objects, "all, a comma list of ids, or object URDF files")->capture_default_str();
  cmd->add_option("--trials", o->trials, "Trials per object and controller")->capture_default_str();
  cmd->add_option("--target-deg", o->target_deg, "Target angle [deg]")->capture_default_str();
  cmd->add_option("--controller", o->controller, "Controller to evaluate (a registry name)")->capture_default_str();
  cmd->add_option("--param", o->params, "A parameter of that controller, key=value (repeatable)");
  cmd->add_option("--lookahead", o->lookahead,
                  "The dpm_stopper's l (0..19; default: the calibration file's, chosen by --lookahead-sweep on "
                  "the training objects)")
      ->check(CLI::Range(0, 19));
  cmd->add_flag("--baselines", o->baselines, "Also run the oracle (upper bound) and timed (open-loop) baselines");
  cmd->add_flag("--lookahead-sweep", o->lookahead_sweep, "The dpm_stopper at every lookahead l = 0..19");
  cmd->add_option("-j,--jobs,--threads", o->threads, "Worker threads (default: all cores); results do not depend on it");
  cmd->add_option("--seed", o->seed, "First trial seed (sensor noise, initial tilt)")->capture_default_str();
  cmd->add_option("--tilt-jitter-deg", o->tilt_jitter_deg, "Seeded initial tilt in +-this [deg]")->capture_default_str();
  cmd->add_option("--settle-s", o->settle_s, "Time after the stop before the final angle is read [s]")
      ->capture_default_str();
  cmd->add_option("--max-duration-s", o->max_duration_s, "Episode limit when nothing stops the object [s]")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON instead of a table");
  cmd->add_option("--out", o->out,
                  "Write the results as JSON (no timings: the same bytes for any number of processes); runs in "
                  "blocks (OUT.blocks) that --resume reuses");
  AddShardedRunOptions(cmd, o->run, kTrialsPerBlock);
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] { Evaluate(*o); });
}

}  // namespace slip::cli

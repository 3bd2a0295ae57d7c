#include "tools/slipsim/evaluate_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/scenario/experiment_scene.h"
#include "engine/scenario/slip_procedure.h"
#include "tools/slipsim/experiment_output.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/objects_command.h"
#include "tools/slipsim/progress_line.h"

namespace slip::cli {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kNever = 3600.0;            // [s] a timed stopper that never closes (calibration slip)
constexpr std::uint64_t kCalibrationSeed = 1000003;  // not a trial seed (trials use seed .. seed + N - 1)

struct Options {
  std::string model;
  std::string objects = "all";
  int trials = 10;
  double target_deg = 90.0;
  std::string controller = "dpm_stopper";
  std::vector<std::string> params;
  int lookahead = 2;  // the dpm_stopper's l: chosen by the sweep on the training objects
  bool baselines = false;
  bool lookahead_sweep = false;
  int threads = 0;
  std::uint64_t seed = 1;
  double tilt_jitter_deg = 2.0;
  double settle_s = 1.0;
  double max_duration_s = 14.0;
  bool json = false;
};

struct EvalObject {
  std::string name;            // id or the URDF's stem
  std::string urdf;
  bool bundled = false;
  int opening = -1;            // [units]
  std::string opening_source;  // "table" or "gridsearch"
  double close_after = -1.0;   // [s] the timed stopper's calibrated time
  double calibration_time_to_target = -1.0;  // [s] free slip, from the slope
};

// one controller as evaluated: registry name, label in the report, its parameters
struct EvalController {
  std::string label;
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;
  bool oracle = false;
};

struct Trial {
  double offset = 0.0;         // [rad]
  double final_angle = 0.0;    // [rad]
  double stop_time = -1.0;     // [s] from the slope
  double time_to_target = -1.0;  // [s] from the slope; -1 = never reached
  bool stopped = false;
  bool failed = false;
  std::string failure;
  double wall = 0.0;           // [s]
};

// the experiment of one trial: rig, seed, a small seeded initial tilt, the controller
ExperimentConfig TrialConfig(const EvalObject& o, const EvalController& c, const Options& opt, std::uint64_t seed,
                             double tilt_jitter) {
  ExperimentConfig e;
  e.robot.rig.object_urdf = o.urdf;
  e.robot.rig.seed = seed;
  std::mt19937_64 rng(seed);
  e.robot.rig.object_tilt = std::uniform_real_distribution<double>(-tilt_jitter, tilt_jitter)(rng);
  e.robot.duration = opt.max_duration_s;
  e.controller = c.name;
  e.target = opt.target_deg * kDegToRad;
  e.params = ControllerParams({}, "evaluate");
  for (const auto& [k, v] : c.params) e.params.Set(k, v);
  e.params.Offer("target_deg", fmt::format("{}", opt.target_deg));
  e.params.Offer("open_units", std::to_string(o.opening));
  return e;
}

// runs until the controller has stopped and `settle` has passed (or the episode ends)
Trial RunTrial(const ExperimentConfig& config, double target, double settle) {
  const auto t0 = std::chrono::steady_clock::now();
  Experiment e(config, BuiltinControllers());
  while (e.StepControl()) {
    const double stop = e.controller().Telemetry().stop_time;
    if (stop >= 0.0 && e.time() >= stop + settle) break;
  }
  const ExperimentMetrics m = e.Metrics();
  Trial t;
  t.failed = m.failed;
  t.failure = m.failure;
  t.final_angle = m.final_angle;
  t.offset = m.final_angle - target;
  t.stopped = m.stop_time >= 0.0;
  const double start = m.slip_start_time;
  if (t.stopped && start >= 0.0) t.stop_time = m.stop_time - start;
  for (const ExperimentSample& s : e.record())
    if (start >= 0.0 && s.time >= start && s.angle >= target) {
      t.time_to_target = s.time - start;
      break;
    }
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

// runs `jobs` on `threads` workers; results land by index, so they do not depend on the thread count
template <typename Job>
void Parallel(int count, int threads, const Job& job, const std::string& what) {
  std::atomic<int> next{0}, done{0};
  std::mutex print;
  std::exception_ptr error;
  ProgressLine progress;
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < count;) {
      try {
        job(i);
      } catch (...) {
        // the first error ends the batch; it is rethrown on the calling thread
        const std::lock_guard<std::mutex> lock(print);
        if (!error) error = std::current_exception();
        next = count;
        return;
      }
      const int d = ++done;
      const std::lock_guard<std::mutex> lock(print);
      progress.Update("evaluate: " + what, d, count);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, std::min(threads, count)); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  progress.Finish();
  if (error) std::rethrow_exception(error);
}

std::vector<EvalObject> SelectObjects(const std::string& spec) {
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
  std::vector<EvalObject> out;
  for (const std::string& n : names) {
    EvalObject o;
    o.urdf = ResolveObjectUrdf(n);  // throws ConfigError for an unknown id or a missing file
    o.bundled = o.urdf != n;
    o.name = o.bundled ? n : std::filesystem::path(n).stem().string();
    if (!o.bundled) NoteInferredObject(o.urdf);
    out.push_back(o);
  }
  return out;
}

// the opening: the measured table for bundled objects, the paper's grid search for a user's URDF
void FindOpening(EvalObject& o) {
  const std::optional<int> table = o.bundled ? BundledOpeningUnits(o.name) : std::nullopt;
  if (table) {
    o.opening = *table;
    o.opening_source = "table";
    return;
  }
  SlipRigConfig rig;
  rig.object_urdf = o.urdf;
  std::cerr << "evaluate: grid search of the opening for " << o.name << "\n";
  const GridSearchResult g = GridSearchOpening(rig);
  if (g.opening_units < 0)
    throw ConfigError(o.urdf + ": no opening in 0..15 units lets the object slip past 90 deg in 7 s (grid search)");
  o.opening = g.opening_units;
  o.opening_source = "gridsearch";
}

// the timed baseline's time, on a calibration seed that is no trial: the free slip's time to the
// target, then a few secant steps so that closing at that time stops the calibration slip on target
void CalibrateTimed(EvalObject& o, const Options& opt) {
  const double target = opt.target_deg * kDegToRad;
  EvalController timed{"timed", "timed_stopper", {{"close_after_s", fmt::format("{}", kNever)}}, false};
  const Trial slip = RunTrial(TrialConfig(o, timed, opt, kCalibrationSeed, 0.0), target, opt.settle_s);
  o.calibration_time_to_target = slip.time_to_target;
  if (slip.time_to_target < 0.0) {
    o.close_after = kNever;  // it never reaches the target: never close
    return;
  }
  auto offset_at = [&](double t) {
    timed.params = {{"close_after_s", fmt::format("{:.4f}", t)}};
    return RunTrial(TrialConfig(o, timed, opt, kCalibrationSeed, 0.0), target, opt.settle_s).offset;
  };
  double t_a = std::max(0.0, slip.time_to_target - 0.05), f_a = offset_at(t_a);
  double t_b = std::max(0.0, t_a - 0.1), f_b = offset_at(t_b);
  for (int i = 0; i < 4 && std::abs(f_a) > 0.5 * kDegToRad && std::abs(f_a - f_b) > 1e-6; ++i) {
    const double t_c = std::clamp(t_a - f_a * (t_a - t_b) / (f_a - f_b), 0.0, slip.time_to_target);
    t_b = t_a;
    f_b = f_a;
    t_a = t_c;
    f_a = offset_at(t_a);
  }
  o.close_after = std::abs(f_b) < std::abs(f_a) ? t_b : t_a;
}

struct Stats {
  double mean = 0.0, std = 0.0, mean_abs = 0.0, max_abs = 0.0;
  int stopped = 0, failed = 0;
  int no_slip = 0;  // trials left out: the object does not reach the target even when nothing stops it
};

// statistics over the trials whose seed slips (`slips[i]`); the others are counted, not averaged
Stats Summarize(const std::vector<Trial>& all, const std::vector<char>& slips) {
  Stats s;
  std::vector<Trial> trials;
  for (size_t i = 0; i < all.size(); ++i) {
    if (slips[i]) {
      trials.push_back(all[i]);
    } else {
      ++s.no_slip;
    }
  }
  if (trials.empty()) return s;
  for (const Trial& t : trials) {
    s.mean += t.offset;
    s.mean_abs += std::abs(t.offset);
    s.max_abs = std::max(s.max_abs, std::abs(t.offset));
    s.stopped += t.stopped ? 1 : 0;
    s.failed += t.failed ? 1 : 0;
  }
  const double n = static_cast<double>(trials.size());
  s.mean /= n;
  s.mean_abs /= n;
  for (const Trial& t : trials) s.std += (t.offset - s.mean) * (t.offset - s.mean);
  s.std = trials.size() > 1 ? std::sqrt(s.std / (n - 1.0)) : 0.0;
  return s;
}

std::vector<EvalController> Controllers(const Options& opt) {
  std::vector<EvalController> out;
  auto with_params = [&](EvalController c) {
    for (const std::string& p : opt.params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0) throw ConfigError("--param '" + p + "': expected key=value");
      c.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
    }
    return c;
  };
  if (!BuiltinControllers().Has(opt.controller))
    BuiltinControllers().Create(opt.controller, ControllerParams({}, "--controller"));  // throws, listing names
  EvalController main{opt.controller, opt.controller, {}, opt.controller == "oracle_stopper"};
  if (opt.controller == "dpm_stopper") {
    if (opt.model.empty()) throw ConfigError("evaluate: the dpm_stopper needs --model MODEL.pt (from `slipsim train`)");
    main.params.emplace_back("model", opt.model);
    const bool given = std::any_of(opt.params.begin(), opt.params.end(),
                                   [](const std::string& p) { return p.rfind("lookahead=", 0) == 0; });
    if (!given && !opt.lookahead_sweep) main.params.emplace_back("lookahead", std::to_string(opt.lookahead));
  }
  if (opt.lookahead_sweep) {
    if (opt.controller != "dpm_stopper") throw ConfigError("--lookahead-sweep: only for --controller dpm_stopper");
    for (int l = 0; l < 20; ++l) {
      EvalController c = main;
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

nlohmann::json StatsJson(const Stats& s) {
  return {{"mean_offset_deg", s.mean * kRadToDeg}, {"std_offset_deg", s.std * kRadToDeg},
          {"mean_abs_offset_deg", s.mean_abs * kRadToDeg}, {"max_abs_offset_deg", s.max_abs * kRadToDeg},
          {"stopped", s.stopped}, {"failed", s.failed}, {"no_slip_trials_excluded", s.no_slip}};
}

void Evaluate(const Options& opt) {
  if (opt.trials < 1) throw ConfigError("--trials: at least 1");
  const auto t_start = std::chrono::steady_clock::now();
  const int threads = opt.threads > 0 ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<EvalController> controllers = Controllers(opt);
  std::vector<EvalObject> objects = SelectObjects(opt.objects);
  // fail fast on a bad model or parameters: build each controller once
  for (const EvalController& c : controllers) {
    ControllerParams p({}, "evaluate");
    for (const auto& [k, v] : c.params) p.Set(k, v);
    p.Offer("target_deg", "90");
    p.Offer("open_units", "0");
    BuiltinControllers().Create(c.name, p);
  }
  for (EvalObject& o : objects) FindOpening(o);
  const bool timed = std::any_of(controllers.begin(), controllers.end(),
                                 [](const EvalController& c) { return c.name == "timed_stopper"; });
  if (timed)
    Parallel(static_cast<int>(objects.size()), threads, [&](int i) { CalibrateTimed(objects[i], opt); },
             "calibrating the timed baseline");
  // per trial seed a free slip (nothing closes the gripper): does the object reach the target at all?
  // Seeds where it does not (it sticks at the opening's edge) are no stopping trial for any controller.
  const int n_o = static_cast<int>(objects.size());
  std::vector<char> slips(static_cast<size_t>(n_o * opt.trials), 1);
  Parallel(n_o * opt.trials, threads, [&](int i) {
    const EvalObject& o = objects[i / opt.trials];
    const EvalController free{"free", "timed_stopper", {{"close_after_s", fmt::format("{}", kNever)}}, false};
    const std::uint64_t seed = opt.seed + static_cast<std::uint64_t>(i % opt.trials);
    slips[i] = RunTrial(TrialConfig(o, free, opt, seed, opt.tilt_jitter_deg * kDegToRad), opt.target_deg * kDegToRad,
                        opt.settle_s).time_to_target >= 0.0;
  }, "free slips");

  // every (object, controller, trial) run, in parallel; seeds seed .. seed + trials - 1 per object
  const int n_c = static_cast<int>(controllers.size());
  const int runs = static_cast<int>(objects.size()) * n_c * opt.trials;
  std::vector<Trial> results(runs);
  Parallel(runs, threads, [&](int i) {
    const EvalObject& o = objects[i / (n_c * opt.trials)];
    EvalController c = controllers[(i / opt.trials) % n_c];
    const std::uint64_t seed = opt.seed + static_cast<std::uint64_t>(i % opt.trials);
    if (c.name == "timed_stopper" && !std::any_of(c.params.begin(), c.params.end(),
                                                  [](const auto& kv) { return kv.first == "close_after_s"; }))
      c.params.emplace_back("close_after_s", fmt::format("{:.4f}", o.close_after));
    results[i] = RunTrial(TrialConfig(o, c, opt, seed, opt.tilt_jitter_deg * kDegToRad), opt.target_deg * kDegToRad,
                          opt.settle_s);
  }, "trials");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  // report: per object and controller, the offsets and their statistics
  nlohmann::json j_objects = nlohmann::json::array();
  std::vector<std::vector<Stats>> stats(objects.size(), std::vector<Stats>(n_c));
  for (size_t oi = 0; oi < objects.size(); ++oi) {
    const EvalObject& o = objects[oi];
    nlohmann::json j_ctrl = nlohmann::json::array();
    for (int ci = 0; ci < n_c; ++ci) {
      const auto first = results.begin() + static_cast<long>((oi * n_c + ci) * opt.trials);
      const std::vector<Trial> trials(first, first + opt.trials);
      const auto slip_first = slips.begin() + static_cast<long>(oi * opt.trials);
      stats[oi][ci] = Summarize(trials, std::vector<char>(slip_first, slip_first + opt.trials));
      nlohmann::json offsets = nlohmann::json::array(), stops = nlohmann::json::array();
      double run_wall = 0.0;
      for (const Trial& t : trials) {
        offsets.push_back(t.offset * kRadToDeg);
        stops.push_back(t.stop_time);
        run_wall += t.wall;
      }
      nlohmann::json jc = StatsJson(stats[oi][ci]);
      jc["controller"] = controllers[ci].label;
      nlohmann::json params = nlohmann::json::object();
      for (const auto& [k, v] : controllers[ci].params) params[k] = v;
      if (controllers[ci].name == "timed_stopper" && !params.contains("close_after_s"))
        params["close_after_s"] = fmt::format("{:.4f}", o.close_after);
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
  if (opt.json) {
    nlohmann::json j{{"target_deg", opt.target_deg}, {"trials", opt.trials}, {"seed", opt.seed},
                     {"tilt_jitter_deg", opt.tilt_jitter_deg}, {"threads", threads}, {"wall_time_s", wall},
                     {"model", opt.model.empty() ? nlohmann::json(nullptr) : nlohmann::json(opt.model)},
                     {"objects", j_objects}, {"summary", summary}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  for (const EvalController& c : controllers)
    if (c.oracle) fmt::print("{}\n", kOracleNotice);
  fmt::print("stopping at {:.0f} deg, {} trials per object (seeds {}..{}, initial tilt +-{:.1f} deg), {:.1f} s wall on "
             "{} threads\n",
             opt.target_deg, opt.trials, opt.seed, opt.seed + opt.trials - 1, opt.tilt_jitter_deg, wall, threads);
  fmt::print("{:<10} {:>4} {:<22} {:>9} {:>8} {:>9} {:>9} {:>8}\n", "object", "open", "controller", "mean[deg]",
             "std", "mean|.|", "max|.|", "stopped");
  for (size_t oi = 0; oi < objects.size(); ++oi)
    for (int ci = 0; ci < n_c; ++ci) {
      const Stats& s = stats[oi][ci];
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
                  "The dpm_stopper's l (0..19; chosen by --lookahead-sweep on train_a,train_b: 2)")
      ->check(CLI::Range(0, 19))
      ->capture_default_str();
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
  AddObjectDefaultsOptions(cmd);
  cmd->callback([o] { Evaluate(*o); });
}

}  // namespace slip::cli

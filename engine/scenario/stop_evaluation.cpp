#include "engine/scenario/stop_evaluation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "engine/core/config_error.h"
#include "engine/scenario/experiment.h"
#include "engine/scenario/slip_procedure.h"

namespace slip {
namespace {

constexpr double kNever = 3600.0;  // [s] a timed stopper that never closes (a free slip)
constexpr double kRadToDeg = 180.0 / M_PI;

std::string Text(double v, int precision = -1) {
  std::ostringstream out;
  if (precision >= 0) out << std::fixed;
  out.precision(precision >= 0 ? precision : 17);
  out << v;
  return out.str();
}

// the experiment of one trial: rig, seed, a small seeded initial tilt, the controller
ExperimentConfig TrialConfig(const StopObject& o, const StopController& c, const StopEvaluationConfig& opt,
                             std::uint64_t seed, double tilt_jitter) {
  ExperimentConfig e;
  e.robot.rig.object_urdf = o.urdf;
  e.robot.rig.seed = seed;
  std::mt19937_64 rng(seed);
  e.robot.rig.object_tilt = std::uniform_real_distribution<double>(-tilt_jitter, tilt_jitter)(rng);
  e.robot.duration = opt.max_duration;
  e.controller = c.name;
  e.target = opt.target;
  e.params = ControllerParams({}, "evaluate");
  for (const auto& [k, v] : c.params) e.params.Set(k, v);
  e.params.Offer("target_deg", Text(opt.target * kRadToDeg));
  e.params.Offer("open_units", std::to_string(o.opening));
  return e;
}

// runs until the controller has stopped and `settle` has passed (or the episode ends)
StopTrial RunTrial(const ExperimentConfig& config, const ControllerRegistry& registry, double target, double settle) {
  const auto t0 = std::chrono::steady_clock::now();
  Experiment e(config, registry);
  while (e.StepControl()) {
    const double stop = e.controller().Telemetry().stop_time;
    if (stop >= 0.0 && e.time() >= stop + settle) break;
  }
  const ExperimentMetrics m = e.Metrics();
  StopTrial t;
  t.failed = m.failed;
  t.failure = m.failure;
  t.deadlines = m.deadlines;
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

// runs job(i) for i in [0, count) on `threads` workers; results land by index, so they do not
// depend on the thread count; the first error ends the batch and is rethrown here
template <typename Job>
void Parallel(int count, int threads, const Job& job, const std::string& what, const StopEvaluationProgress& progress) {
  std::atomic<int> next{0}, done{0};
  std::mutex lock;
  std::exception_ptr error;
  auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < count;) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!error) error = std::current_exception();
        next = count;
        return;
      }
      const int d = ++done;
      const std::lock_guard<std::mutex> guard(lock);
      if (progress) progress(what, d, count);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, std::min(threads, count)); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// the opening of an object without one: the paper's grid search
void FindOpening(StopObject& o) {
  if (o.opening >= 0) return;
  SlipRigConfig rig;
  rig.object_urdf = o.urdf;
  const GridSearchResult g = GridSearchOpening(rig);
  if (g.opening_units < 0)
    throw ConfigError(o.urdf + ": no opening in 0..15 units lets the object slip past 90 deg in 7 s (grid search)");
  o.opening = g.opening_units;
  o.opening_source = "gridsearch";
}

// the timed baseline's time, on a calibration seed that is no trial: the free slip's time to the
// target, then a few secant steps so that closing at that time stops the calibration slip on target
void CalibrateTimed(StopObject& o, const StopEvaluationConfig& opt, const ControllerRegistry& registry) {
  StopController timed{"timed", "timed_stopper", {{"close_after_s", Text(kNever)}}, false};
  const StopTrial slip =
      RunTrial(TrialConfig(o, timed, opt, kStopCalibrationSeed, 0.0), registry, opt.target, opt.settle);
  o.calibration_time_to_target = slip.time_to_target;
  if (slip.time_to_target < 0.0) {
    o.close_after = kNever;  // it never reaches the target: never close
    return;
  }
  auto offset_at = [&](double t) {
    timed.params = {{"close_after_s", Text(t, 4)}};
    return RunTrial(TrialConfig(o, timed, opt, kStopCalibrationSeed, 0.0), registry, opt.target, opt.settle).offset;
  };
  double t_a = std::max(0.0, slip.time_to_target - 0.05), f_a = offset_at(t_a);
  double t_b = std::max(0.0, t_a - 0.1), f_b = offset_at(t_b);
  for (int i = 0; i < 4 && std::abs(f_a) > 0.5 / kRadToDeg && std::abs(f_a - f_b) > 1e-6; ++i) {
    const double t_c = std::clamp(t_a - f_a * (t_a - t_b) / (f_a - f_b), 0.0, slip.time_to_target);
    t_b = t_a;
    f_b = f_a;
    t_a = t_c;
    f_a = offset_at(t_a);
  }
  o.close_after = std::abs(f_b) < std::abs(f_a) ? t_b : t_a;
}

bool HasParam(const StopController& c, const std::string& key) {
  return std::any_of(c.params.begin(), c.params.end(), [&](const auto& kv) { return kv.first == key; });
}

}  // namespace

StopController ControllerAsRun(const StopController& controller, const StopObject& object) {
  StopController c = controller;
  if (c.name == "timed_stopper" && !HasParam(c, "close_after_s")) c.params.emplace_back("close_after_s", Text(object.close_after, 4));
  return c;
}

StopStats SummarizeStopTrials(const std::vector<StopTrial>& all, const std::vector<char>& slips) {
  StopStats s;
  for (const StopTrial& t : all) {
    s.deadlines.step_overruns += t.deadlines.step_overruns;
    s.deadlines.tick_overruns += t.deadlines.tick_overruns;
    s.deadlines.late_reads += t.deadlines.late_reads;
  }
  std::vector<StopTrial> trials;
  for (size_t i = 0; i < all.size(); ++i) {
    if (slips[i]) {
      trials.push_back(all[i]);
    } else {
      ++s.no_slip;
    }
  }
  if (trials.empty()) return s;
  for (const StopTrial& t : trials) {
    s.mean += t.offset;
    s.mean_abs += std::abs(t.offset);
    s.max_abs = std::max(s.max_abs, std::abs(t.offset));
    s.stopped += t.stopped ? 1 : 0;
    s.failed += t.failed ? 1 : 0;
  }
  const double n = static_cast<double>(trials.size());
  s.mean /= n;
  s.mean_abs /= n;
  for (const StopTrial& t : trials) s.std += (t.offset - s.mean) * (t.offset - s.mean);
  s.std = trials.size() > 1 ? std::sqrt(s.std / (n - 1.0)) : 0.0;
  return s;
}

nlohmann::json StopTrialToJson(const StopTrial& t) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"offset", number(t.offset)},
          {"final_angle", number(t.final_angle)},
          {"stop_time", number(t.stop_time)},
          {"time_to_target", number(t.time_to_target)},
          {"stopped", t.stopped},
          {"failed", t.failed},
          {"failure", t.failure},
          {"step_overruns", t.deadlines.step_overruns},
          {"tick_overruns", t.deadlines.tick_overruns},
          {"late_reads", t.deadlines.late_reads},
          {"wall", t.wall}};
}

StopTrial StopTrialFromJson(const nlohmann::json& j) {
  auto number = [&](const char* key) {
    const nlohmann::json& v = j.at(key);
    return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
  };
  StopTrial t;
  t.offset = number("offset");
  t.final_angle = number("final_angle");
  t.stop_time = number("stop_time");
  t.time_to_target = number("time_to_target");
  t.stopped = j.at("stopped").get<bool>();
  t.failed = j.at("failed").get<bool>();
  t.failure = j.at("failure").get<std::string>();
  t.deadlines.step_overruns = j.at("step_overruns").get<std::int64_t>();
  t.deadlines.tick_overruns = j.at("tick_overruns").get<std::int64_t>();
  t.deadlines.late_reads = j.at("late_reads").get<std::int64_t>();
  t.wall = j.at("wall").get<double>();
  return t;
}

StopBatchRunner ThreadedStopBatchRunner(int threads, const StopEvaluationProgress& progress) {
  return [threads, progress](const std::string& what, int count, const std::function<nlohmann::json(int)>& job) {
    std::vector<nlohmann::json> out(static_cast<size_t>(count));
    Parallel(count, threads, [&](int i) { out[static_cast<size_t>(i)] = job(i); }, what, progress);
    return out;
  };
}

StopEvaluationResult EvaluateStopping(const StopEvaluationConfig& opt, const ControllerRegistry& registry,
                                      const StopEvaluationProgress& progress, const StopBatchRunner& batch_runner) {
  if (opt.trials < 1) throw ConfigError("evaluate: trials: at least 1");
  if (opt.objects.empty()) throw ConfigError("evaluate: no objects");
  const auto t_start = std::chrono::steady_clock::now();
  StopEvaluationResult r;
  r.threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const StopBatchRunner run = batch_runner ? batch_runner : ThreadedStopBatchRunner(r.threads, progress);
  r.objects = opt.objects;
  const std::vector<StopController>& controllers = opt.controllers;
  // fail fast on a bad model or parameters: build each controller once
  for (const StopController& c : controllers) {
    ControllerParams p({}, "evaluate");
    for (const auto& [k, v] : c.params) p.Set(k, v);
    p.Offer("target_deg", "90");
    p.Offer("open_units", "0");
    registry.Create(c.name, p);
  }
  const int n_o = static_cast<int>(r.objects.size());
  // 1. openings of the objects without one (the grid search), one object a job
  const std::vector<nlohmann::json> openings = run("openings", n_o, [&](int i) {
    StopObject o = r.objects[static_cast<size_t>(i)];
    FindOpening(o);
    return nlohmann::json{{"opening", o.opening}, {"source", o.opening_source}};
  });
  for (int i = 0; i < n_o; ++i) {
    r.objects[static_cast<size_t>(i)].opening = openings[static_cast<size_t>(i)].at("opening").get<int>();
    r.objects[static_cast<size_t>(i)].opening_source = openings[static_cast<size_t>(i)].at("source").get<std::string>();
  }
  // 2. the timed baseline's calibration, one object a job
  const bool timed = std::any_of(controllers.begin(), controllers.end(),
                                 [](const StopController& c) { return c.name == "timed_stopper"; });
  if (timed) {
    const std::vector<nlohmann::json> calibrated = run("calibrating the timed baseline", n_o, [&](int i) {
      StopObject o = r.objects[static_cast<size_t>(i)];
      CalibrateTimed(o, opt, registry);
      return nlohmann::json{{"close_after", o.close_after}, {"time_to_target", o.calibration_time_to_target}};
    });
    for (int i = 0; i < n_o; ++i) {
      r.objects[static_cast<size_t>(i)].close_after = calibrated[static_cast<size_t>(i)].at("close_after").get<double>();
      r.objects[static_cast<size_t>(i)].calibration_time_to_target =
          calibrated[static_cast<size_t>(i)].at("time_to_target").get<double>();
    }
  }
  // 3. every run: first per trial seed a free slip (nothing closes the gripper: does the object reach
  // the target at all? Seeds where it does not are no stopping trial for any controller), then every
  // (object, controller, trial)
  const int n_c = static_cast<int>(controllers.size());
  const int free_slips = n_o * opt.trials, runs = n_o * n_c * opt.trials;
  const std::vector<nlohmann::json> results = run("trials", free_slips + runs, [&](int i) {
    if (i < free_slips) {
      const StopObject& o = r.objects[static_cast<size_t>(i / opt.trials)];
      const StopController free{"free", "free_slip", {}, false};
      const std::uint64_t seed = opt.seed + static_cast<std::uint64_t>(i % opt.trials);
      return nlohmann::json{{"reaches_target", RunTrial(TrialConfig(o, free, opt, seed, opt.tilt_jitter), registry,
                                                        opt.target, opt.settle)
                                                   .time_to_target >= 0.0}};
    }
    const int k = i - free_slips;
    const StopObject& o = r.objects[static_cast<size_t>(k / (n_c * opt.trials))];
    const StopController c = ControllerAsRun(controllers[static_cast<size_t>((k / opt.trials) % n_c)], o);
    const std::uint64_t seed = opt.seed + static_cast<std::uint64_t>(k % opt.trials);
    return StopTrialToJson(RunTrial(TrialConfig(o, c, opt, seed, opt.tilt_jitter), registry, opt.target, opt.settle));
  });
  r.slips.resize(static_cast<size_t>(free_slips));
  for (int i = 0; i < free_slips; ++i)
    r.slips[static_cast<size_t>(i)] = results[static_cast<size_t>(i)].at("reaches_target").get<bool>() ? 1 : 0;
  r.trials.resize(static_cast<size_t>(runs));
  for (int k = 0; k < runs; ++k) r.trials[static_cast<size_t>(k)] = StopTrialFromJson(results[static_cast<size_t>(free_slips + k)]);

  r.stats.assign(r.objects.size(), std::vector<StopStats>(static_cast<size_t>(n_c)));
  for (int oi = 0; oi < n_o; ++oi)
    for (int ci = 0; ci < n_c; ++ci) {
      const auto first = r.trials.begin() + static_cast<long>((oi * n_c + ci) * opt.trials);
      const auto slip_first = r.slips.begin() + static_cast<long>(oi * opt.trials);
      r.stats[oi][ci] = SummarizeStopTrials(std::vector<StopTrial>(first, first + opt.trials),
                                            std::vector<char>(slip_first, slip_first + opt.trials));
    }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

}  // namespace slip

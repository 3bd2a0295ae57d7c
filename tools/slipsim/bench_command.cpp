#include "tools/slipsim/bench_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/scenario/experiment_scene.h"
#include "tools/slipsim/experiment_output.h"
#include "slip_build_info.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// the benchmarked experiments: the scene files of the repository, each with its own fixed seed
struct BenchCase {
  const char* name;
  const char* scene;  // relative to the source tree
};
constexpr BenchCase kCases[] = {
    {"stop_train_b", "scenes/stop/stop_train_b.yaml"},
    {"keep_orientation", "scenes/dynamic/dynamic_keep_orientation.yaml"},
    {"centrifugal", "scenes/dynamic/dynamic_centrifugal.yaml"},
};

struct BenchOptions {
  std::string model = "out/reproduce/model.pt";
  double duration = 0.0;        // [s] 0 = each scene's own
  std::string estimator;        // empty = the scenes' (dpm); "oracle" for the ground-truth baselines
  bool json = false;
};

nlohmann::json RunCase(const BenchCase& b, const BenchOptions& o) {
  std::vector<std::string> overrides;
  if (o.estimator != "oracle") overrides.push_back("controller.params.model=" + o.model);
  if (!o.estimator.empty()) overrides.push_back("controller.params.estimator=" + o.estimator);
  std::string scene = std::string(SLIP_SOURCE_DIR) + "/" + b.scene;
  SceneConfig config = LoadScene(scene, overrides);
  ExperimentConfig c = ExperimentConfigFromScene(config);
  if (o.estimator == "oracle" && c.controller == "dpm_stopper") {
    // the stopping experiment's ground-truth baseline is its own controller
    c.controller = "oracle_stopper";
    ControllerParams p(std::map<std::string, std::string>{}, c.params.source());
    for (const auto& [k, v] : c.params.values())
      if (k != "model" && k != "estimator" && k != "lookahead") p.Offer(k, v);
    c.params = p;
  }
  if (o.duration > 0.0) c.robot.duration = o.duration;
  if (!o.json) std::cerr << "bench: " << b.name << " (" << c.controller << ", " << c.robot.duration << " s simulated)\n";
  Experiment e(c, BuiltinControllers());
  const ExperimentMetrics m = e.Run();
  // controller share of the wall time: ticks x median Step latency (the rest is physics, sensors, IO)
  const double controller_seconds = static_cast<double>(m.ticks) * m.step_latency.p50;
  nlohmann::json j;
  j["experiment"] = b.name;
  j["scene"] = b.scene;
  j["seed"] = c.robot.rig.seed;
  j["controller"] = c.controller;
  j["params"] = c.params.values();  // what the controller ran with (the calibrated opening and lookahead included)
  j["simulated_s"] = m.duration;
  j["wall_s"] = m.wall_seconds;
  j["real_time_factor"] = m.wall_seconds > 0.0 ? m.duration / m.wall_seconds : 0.0;
  j["step_latency_p50_us"] = m.step_latency.p50 * 1e6;
  j["step_latency_p99_us"] = m.step_latency.p99 * 1e6;
  j["missed_deadlines"] = DeadlinesJson(m.deadlines);
  j["physics_share"] = m.wall_seconds > 0.0 ? std::max(0.0, 1.0 - controller_seconds / m.wall_seconds) : 0.0;
  nlohmann::json r = ExperimentMetricsJson(m);
  r["final_phase"] = e.record().empty() ? "" : ControllerPhaseName(e.record().back().phase);
  j["results"] = r;
  return j;
}

void PrintText(const nlohmann::json& j) {
  const nlohmann::json& r = j["results"];
  fmt::print("{:<17} {:>6.2f} s sim  RTF {:>5.1f}x  step p50 {:>6.1f} us  p99 {:>6.1f} us  physics {:>5.1f} %  "
             "missed deadlines {}\n",
             j["experiment"].get<std::string>(), j["simulated_s"].get<double>(), j["real_time_factor"].get<double>(),
             j["step_latency_p50_us"].get<double>(), j["step_latency_p99_us"].get<double>(),
             100.0 * j["physics_share"].get<double>(), j["missed_deadlines"]["total"].get<std::int64_t>());
  const std::string name = j["experiment"].get<std::string>();
  if (name == "keep_orientation") {
    fmt::print("{:<17} drift {:.2f} deg while the wrist turned {:.1f} deg (final tilt {:.2f} deg, phase {})\n", "",
               r["max_orientation_drift_deg"].get<double>(), r["orientation_turn_deg"].get<double>(),
               r["final_angle_deg"].get<double>(), r["final_phase"].get<std::string>());
  } else {
    fmt::print("{:<17} final {:.2f} deg, offset {:+.2f} deg, max {:.2f} deg, stop at {:.2f} s, max tool rotation {:.2f} deg ({})\n",
               "", r["final_angle_deg"].get<double>(), r["offset_deg"].get<double>(), r["max_angle_deg"].get<double>(),
               r["stop_time_s"].get<double>(), r["max_tool_rotation_deg"].get<double>(),
               r["final_phase"].get<std::string>());
  }
  if (r.value("oracle", false)) fmt::print("{:<17} {}\n", "", kOracleNotice);
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Headless benchmark: the stopping experiment (train_b, 90 deg) and the dynamic experiments "
               "(keep orientation, centrifugal), fixed seeds: real-time factor, controller step latency, results");
  cmd->add_option("--model", o->model, "DPM model file (default: what tools/run reproduce trains)")
      ->capture_default_str();
  cmd->add_option("--duration-s", o->duration, "Simulated seconds per experiment (default: each scene's)")
      ->check(CLI::Range(0.0, 600.0));
  cmd->add_option("--estimator", o->estimator, "oracle: the ground-truth baselines instead of the DPM")
      ->check(CLI::IsMember({"dpm", "oracle"}));
  cmd->add_flag("--json", o->json, "Print JSON");
  cmd->callback([o] {
    if (o->estimator != "oracle" && !std::filesystem::is_regular_file(o->model))
      throw ConfigError(o->model + ": no such model file: train one (tools/run reproduce, or slipsim collect + "
                        "slipsim train) or pass --model FILE (or --estimator oracle)");
    nlohmann::json all = nlohmann::json::array();
    for (const BenchCase& b : kCases) {
      all.push_back(RunCase(b, *o));
      if (!o->json) PrintText(all.back());
    }
    if (o->json) {
      nlohmann::json j;
      j["model"] = o->estimator == "oracle" ? "" : o->model;
      j["estimator"] = o->estimator.empty() ? "dpm" : o->estimator;
      j["experiments"] = all;
      std::cout << j.dump(2) << "\n";
    }
  });
}

}  // namespace slip::cli

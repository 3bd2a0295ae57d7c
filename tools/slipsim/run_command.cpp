#include "tools/slipsim/run_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/builtin_controllers.h"
#include "engine/core/config_error.h"
#include "engine/scenario/experiment_scene.h"
#include "engine/scenario/scene_run.h"
#include "tools/slipsim/experiment_output.h"
#include "tools/slipsim/object_options.h"
#include "tools/slipsim/slip_command.h"

namespace slip::cli {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

nlohmann::json ToJson(const RunSummary& s) {
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectReport& o : s.objects)
    objects.push_back({{"name", o.name},
                       {"final_com_m", {o.final_position_W.x(), o.final_position_W.y(), o.final_position_W.z()}},
                       {"slip_distance_mm", o.slip_distance * 1e3},
                       {"rotation_in_grasp_deg", o.rotation_in_grasp * kRadToDeg},
                       {"pad_normal_force_n", {o.pad_normal_force[0], o.pad_normal_force[1]}}});
  nlohmann::json joints = nlohmann::json::array();
  for (double q : s.final_joints) joints.push_back(q * kRadToDeg);
  return {{"scene", s.scene},
          {"seed", s.seed},
          {"sim_time_s", s.sim_time},
          {"steps", s.steps},
          {"wall_time_s", s.wall_time},
          {"real_time_factor", s.real_time_factor},
          {"failed", s.failed},
          {"failure", s.failure},
          {"final_joints_deg", joints},
          {"max_tracking_error_deg", s.max_tracking_error * kRadToDeg},
          {"objects", objects},
          {"trajectory_hash", fmt::format("{:016x}", s.trajectory_hash)}};
}

void PrintText(const RunSummary& s) {
  fmt::print("scene {} (seed {}): {:.3f} s simulated in {} steps, {:.3f} s wall, {:.1f}x real time\n", s.scene,
             s.seed, s.sim_time, s.steps, s.wall_time, s.real_time_factor);
  fmt::print("status: {}\n", s.failed ? "FAILED: " + s.failure : "ok");
  if (!s.final_joints.empty()) {
    fmt::print("arm joints [deg]:");
    for (double q : s.final_joints) fmt::print(" {:.2f}", q * kRadToDeg);
    fmt::print("  (max tracking error {:.4f} deg)\n", s.max_tracking_error * kRadToDeg);
  }
  for (const ObjectReport& o : s.objects)
    fmt::print("object {}: COM ({:.4f}, {:.4f}, {:.4f}) m, moved {:.2f} mm and turned {:.2f} deg in the grasp, "
               "pad forces {:.1f} / {:.1f} N\n",
               o.name, o.final_position_W.x(), o.final_position_W.y(), o.final_position_W.z(), o.slip_distance * 1e3,
               o.rotation_in_grasp * kRadToDeg, o.pad_normal_force[0], o.pad_normal_force[1]);
  fmt::print("trajectory hash {:016x}\n", s.trajectory_hash);
}

struct ExperimentOptions {
  std::vector<std::string> set, params;
  std::string controller, csv;
};

// a controlled experiment: scene -> ExperimentConfig (with the command line's overrides) -> run
void RunExperimentScene(SceneConfig config, const ExperimentOptions& o, double duration, bool json) {
  if (!o.controller.empty() && o.controller != config.controller->name) {
    config.controller->name = o.controller;
    config.controller->params.clear();  // the scene's parameters belong to its own controller
  }
  ExperimentConfig c = ExperimentConfigFromScene(config);
  if (duration >= 0.0) c.robot.duration = duration;
  for (const std::string& p : o.params) {
    ControllerParams parsed({}, "--param");
    parsed.SetFromAssignment(p);
    for (const auto& [k, v] : parsed.values()) c.params.Set(k, v);
  }
  Experiment e(c, BuiltinControllers());
  const ExperimentMetrics m = e.Run();
  if (!o.csv.empty()) WriteExperimentCsv(o.csv, e);
  if (json) {
    nlohmann::json j = ExperimentMetricsJson(m);
    j["scene"] = config.name;
    j["seed"] = config.seed;
    j["object"] = config.experiment->object;
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : c.params.values()) params[k] = v;
    j["params"] = params;
    std::cout << j.dump(2) << "\n";
  } else {
    PrintExperimentText(config.name, m, config.metrics);
  }
  if (m.failed) throw CLI::RuntimeError(1);
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a scene file headless and print a summary");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto duration = std::make_shared<double>(-1.0);
  cmd->add_option("scene", *file, "Scene file (YAML, see scenes/README.md)")->required();
  cmd->add_option("--duration-s", *duration, "Override the scene's duration [s]");
  cmd->add_flag("--json", *json, "Print JSON instead of text");
  auto x = std::make_shared<ExperimentOptions>();
  cmd->add_option("--set", x->set, "Override a scene key: dotted.key=value (YAML value), e.g. experiment.target_deg=60");
  cmd->add_option("--controller", x->controller, "Experiment scenes: run this controller instead of the scene's");
  cmd->add_option("--param", x->params, "Experiment scenes: a controller parameter key=value (repeatable)");
  cmd->add_option("--csv", x->csv, "Experiment scenes: write the per-tick record to this CSV");
  AddObjectDefaultsOptions(cmd);
  cmd->callback([=] {
    SceneConfig config = LoadScene(*file, x->set);
    if (config.experiment) return RunExperimentScene(config, *x, *duration, *json);
    if (!x->controller.empty() || !x->params.empty() || !x->csv.empty())
      throw ConfigError(*file + ": --controller, --param and --csv need a scene with an 'experiment' block");
    if (*duration >= 0.0) config.duration = *duration;
    if (config.slip) {
      // a slip experiment: the paper's procedure on the slip rig
      if (*duration >= 0.0) config.slip->seconds = *duration;
      const SlipRigConfig rig = SlipRigFromScene(config);
      const SlipProcedureConfig procedure = SlipProcedureFromScene(config);
      const SlipResult r = RunSlip(rig, procedure);
      PrintSlipResult(r, rig, procedure, *json);
      if (r.failed) throw CLI::RuntimeError(1);
      return;
    }
    SceneRun run(config);
    const RunSummary summary = run.Run();
    if (*json) {
      std::cout << ToJson(summary).dump(2) << "\n";
    } else {
      PrintText(summary);
    }
    if (summary.failed) throw CLI::RuntimeError(1);
  });
}

}  // namespace slip::cli

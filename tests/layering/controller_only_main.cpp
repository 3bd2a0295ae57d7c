// slip_controller_only: a program built from the controllers and their libraries alone (engine/core and
// the DPM's inference library), as a process on the robot would be. It builds the registry, writes a
// small random DPM as a plain weight file, loads it through the dpm_stopper's `model` parameter, and
// steps every registered controller on synthetic observations. Exit 0 when every controller gave
// finite commands; its dynamic dependencies are checked by needed_libraries_test.sh.

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>

#include "controllers/builtin_controllers.h"
#include "engine/dpm/dpm_weight_file.h"
#include "tests/controllers/synthetic_observations.h"
#include "tests/controllers/test_dpm_models.h"

namespace {

bool Finite(const slip::Command& c) {
  for (double q : c.joint_targets)
    if (!std::isfinite(q)) return false;
  return std::isfinite(c.tool_rotation);
}

}  // namespace

int main() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("slip_controller_only_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string model = (dir / "random.weights.json").string();
  int failures = 0;
  try {
    slip::WriteDpmWeightFile(model, *slip::testing::MakeRandomDpmModel(7));
    const std::map<std::string, std::map<std::string, std::string>> params = {
        {"dpm_stopper", {{"model", model}, {"validation_deg", "360"}, {"target_deg", "200"}}},
        {"timed_stopper", {{"close_after_s", "0.5"}}},
        {"hold_orientation", {{"model", model}}},
        {"centrifugal_whip", {{"model", model}}},
    };
    const slip::ControllerRegistry& registry = slip::BuiltinControllers();
    for (const std::string& name : registry.Names()) {
      const auto it = params.find(name);
      auto controller = registry.Create(
          name, slip::ControllerParams(it == params.end() ? std::map<std::string, std::string>{} : it->second, "test"));
      slip::testing::SyntheticRun run;
      run.oracle = controller->Info().reads_oracle;
      const auto obs = slip::testing::MakeObservations(run, 300);
      controller->Reset(slip::RobotDescription{}, obs[0]);
      int bad = 0;
      for (size_t i = 1; i < obs.size(); ++i) bad += Finite(controller->Step(obs[i])) ? 0 : 1;
      std::printf("%-18s %zu steps, phase %s%s\n", name.c_str(), obs.size() - 1, ControllerPhaseName(controller->Telemetry().phase),
                  bad ? ", NON-FINITE COMMANDS" : "");
      failures += bad ? 1 : 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    failures = 1;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return failures == 0 ? 0 : 1;
}

// World step of the arm + gripper + object scene (scenes/basics/basics_arm_hold.yaml).
// The "real_time_factor" counter is simulated seconds per wall-clock second.

#include <benchmark/benchmark.h>

#include <string>

#include "engine/scenario/scene_run.h"
#include "slip_build_info.h"

namespace slip {
namespace {

const std::string kScene = std::string(SLIP_SOURCE_DIR) + "/scenes/basics/basics_arm_hold.yaml";

void BM_ArmGripperObjectStep(benchmark::State& state) {
  SceneConfig config = LoadScene(kScene);
  config.world.solver_iterations = static_cast<int>(state.range(0));
  SceneRun run(config);
  for (int i = 0; i < 200; ++i) run.Step();  // settle the grasp first
  for (auto _ : state) benchmark::DoNotOptimize(run.Step());
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * config.world.dt, benchmark::Counter::kIsRate);
  state.counters["failed"] = run.world().failed() ? 1.0 : 0.0;
}
BENCHMARK(BM_ArmGripperObjectStep)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_SceneSetup(benchmark::State& state) {
  const SceneConfig config = LoadScene(kScene);
  for (auto _ : state) {
    SceneRun run(config);
    benchmark::DoNotOptimize(&run);
  }
}
BENCHMARK(BM_SceneSetup)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace slip

BENCHMARK_MAIN();

// The pinch pivot on three models side by side, in one run on one machine (README "MuJoCo peer"):
// the MuJoCo peer, slipsim's slip rig (tactile on, force mode) and the pivot ODE, for Training B
// from the paper's start slope at three grip forces around the force where the ODE just slips.
// Prints t90 / t150 and each simulator's speed (x real time of its stepping loop), then Google
// Benchmark timings of one 1 kHz step of each.
//
//   slip_bench_peer [--json FILE] [--skip-step-benchmarks] [--benchmark_* flags]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "engine/scenario/slip_procedure.h"
#include "tests/benchmarks/peer_pivot_runs.h"

namespace slip {
namespace {

constexpr double kFactors[] = {0.9, 0.95, 1.0};  // of the ODE's slip force
constexpr double kBenchFactor = 0.95;           // the step benchmarks' grip
constexpr double kSpeedSeconds = 4.0;           // simulated time each speed measurement covers [s]
constexpr double kDeg = M_PI / 180.0;
constexpr double kEpisodeEnd = 150.0 * kDeg;    // the step benchmarks start over from the release here

PeerTask Task() {
  PeerTask task;
  task.tilt = SlipProcedureConfig{}.slope;
  return task;
}

// the step benchmarks' grip, computed once
double BenchForce() {
  static const double force = kBenchFactor * OdeSlipForce(PeerPivotQuantities(Task()), Task());
  return force;
}

// one 1 kHz step while the object turns in the grasp: from the release to 150 deg, over and over
// (past it MuJoCo's Coulomb grip lets go and its steps would be contact-free)
void BM_MujocoPeerStep(benchmark::State& state) {
  const PeerTask task = Task();
  MujocoPinchPivot peer(PeerSpec(task));
  peer.HoldObject(true);
  peer.CommandForce(BenchForce());
  for (int i = 0; i < 400; ++i) peer.Step();
  peer.HoldObject(false);
  peer.SaveState();
  for (auto _ : state) {
    peer.Step();
    if (peer.angle() >= kEpisodeEnd) {
      state.PauseTiming();
      peer.RestoreState();
      state.ResumeTiming();
    }
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * peer.spec().dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MujocoPeerStep)->Unit(benchmark::kMicrosecond);

std::unique_ptr<SlipRig> ReleasedRig(const SlipRigConfig& config) {
  auto rig = std::make_unique<SlipRig>(config);
  rig->HoldObject(true);
  rig->CommandGripperForce(BenchForce());
  for (int i = 0; i < 400; ++i) rig->Step();
  rig->HoldObject(false);
  return rig;
}

void BM_SlipRigPeerStep(benchmark::State& state) {
  const SlipRigConfig config = PeerRigConfig(Task());
  std::unique_ptr<SlipRig> rig = ReleasedRig(config);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rig->Step());
    if (rig->truth().angle >= kEpisodeEnd) {
      state.PauseTiming();
      rig = ReleasedRig(config);
      state.ResumeTiming();
    }
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * config.world.dt, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SlipRigPeerStep)->Unit(benchmark::kMicrosecond);

// the console reporter, keeping each benchmark's time per step for the JSON
class KeepingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (!r.error_occurred && r.run_type == Run::RT_Iteration)
        step_us[r.benchmark_name()] = {{"wall_us", r.GetAdjustedRealTime()}, {"cpu_us", r.GetAdjustedCPUTime()}};
    ConsoleReporter::ReportRuns(runs);
  }
  nlohmann::json step_us = nlohmann::json::object();  // per benchmark: wall and CPU time of one step [us]
};

nlohmann::json RunJson(const PivotRun& r, const LoopSpeed* speed) {
  nlohmann::json j = {{"t90_s", r.t90 >= 0.0 ? nlohmann::json(r.t90) : nlohmann::json()},
                      {"t150_s", r.t150 >= 0.0 ? nlohmann::json(r.t150) : nlohmann::json()},
                      {"normal_force_n", r.normal_force}};
  if (speed) {
    j["speed"] = {{"simulated_s", speed->simulated_seconds},
                  {"wall_s", speed->wall_seconds},
                  {"cpu_s", speed->cpu_seconds},
                  {"real_time_factor", speed->RealTimeFactor()},
                  {"real_time_factor_cpu", speed->CpuRealTimeFactor()}};
  }
  return j;
}

std::string Time(double t) {
  char b[32];
  if (t < 0.0) return "   never";
  std::snprintf(b, sizeof b, "%8.3f", t);
  return b;
}

void PrintRow(const char* model, const PivotRun& r, const LoopSpeed* speed) {
  std::printf("           %-12s %7.3f %s %s", model, r.normal_force, Time(r.t90).c_str(), Time(r.t150).c_str());
  if (speed) std::printf(" %10.1f %10.1f", speed->RealTimeFactor(), speed->CpuRealTimeFactor());
  std::printf("\n");
}

int Usage(const char* problem) {
  std::fprintf(stderr, "slip_bench_peer: %s\nusage: slip_bench_peer [--json FILE] [--skip-step-benchmarks] "
                       "[--benchmark_* flags]\n", problem);
  return 2;
}

int Main(int argc, char** argv) {
  std::string json_file;
  bool step_benchmarks = true;
  std::vector<char*> bench_args{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      if (i + 1 >= argc) return Usage("--json needs a file name");
      json_file = argv[++i];
    } else if (a == "--skip-step-benchmarks") {
      step_benchmarks = false;
    } else if (a.rfind("--benchmark_", 0) == 0) {
      bench_args.push_back(argv[i]);
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: slip_bench_peer [--json FILE] [--skip-step-benchmarks] [--benchmark_* flags]\n");
      return 0;
    } else {
      return Usage(("unknown argument '" + a + "'").c_str());
    }
  }

  std::ofstream json;  // opened first: an unwritable file fails before the run
  if (!json_file.empty()) {
    json.open(json_file);
    if (!json) {
      std::fprintf(stderr, "slip_bench_peer: %s: cannot write\n", json_file.c_str());
      return 2;
    }
  }

  const PeerTask task = Task();
  const PinchPeerSpec spec = PeerSpec(task);
  const PivotQuantities q = PeerPivotQuantities(task);
  const double slip_force = OdeSlipForce(q, task);
  std::printf("Pinch pivot, three models, one run: %s from %.1f deg, held %.1f s (no gravity), then %.1f s free; "
              "1 kHz; %s; %u hardware threads\n",
              task.object.c_str(), task.tilt * 180.0 / M_PI, task.hold_seconds, task.slip_seconds,
              MujocoVersion().c_str(), std::thread::hardware_concurrency());
  std::printf("object: m %.4f kg, COM %.1f mm from the grasp axis, I %.4g kg m^2 about it; pads: mu %.2f, patch "
              "r_mean %.2f mm -> MuJoCo torsion %.3f mm\n",
              q.mass, q.com_distance * 1e3, q.inertia_about_axis, spec.friction, spec.patch_mean_radius * 1e3,
              spec.TorsionalFriction() * 1e3);
  std::printf("F*: the largest grip per pad at which the ODE (rig's laws) turns past 150 deg within %.1f s = %.4f N\n",
              task.slip_seconds, slip_force);
  std::printf("MuJoCo's own static breakaway (elliptic cone, each pad W/2 and half the gravity torque): %.4f N\n",
              PeerBreakawayForce(spec));
  std::printf("%-10s %-12s %7s %8s %8s %10s %10s\n", "grip", "model", "N [N]", "t90 [s]", "t150 [s]", "x rt wall",
              "x rt cpu");

  nlohmann::json out;
  out["task"] = {{"object", task.object},          {"tilt_deg", task.tilt * 180.0 / M_PI},
                 {"hold_s", task.hold_seconds},     {"slip_s", task.slip_seconds},
                 {"dt_s", spec.dt},                 {"mujoco", MujocoVersion()},
                 {"hardware_threads", std::thread::hardware_concurrency()}};
  out["quantities"] = {{"mass_kg", q.mass},
                       {"com_distance_m", q.com_distance},
                       {"inertia_about_axis_kg_m2", q.inertia_about_axis},
                       {"friction", spec.friction},
                       {"patch_mean_radius_m", spec.patch_mean_radius},
                       {"mujoco_torsional_friction_m", spec.TorsionalFriction()},
                       {"rig_kinetic_ratio", q.rubber.kinetic_ratio},
                       {"rig_rate_strengthening", q.rubber.rate_strengthening},
                       {"rig_reference_slip_speed_m_s", q.rubber.reference_speed},
                       {"rig_limit_surface", q.limit_surface}};
  out["ode_slip_force_n"] = slip_force;
  out["mujoco_breakaway_force_n"] = PeerBreakawayForce(spec);
  for (double factor : kFactors) {
    const double force = factor * slip_force;
    const PivotRun mujoco = RunMujocoPivot(spec, task, force);
    const PivotRun rig = RunRigPivot(task, force);
    const PivotRun ode = RunOdePivot(q, task, force, true);
    const PivotRun coulomb = RunOdePivot(q, task, force, false);
    // the speed over the span both simulators hold the object and turn it (MuJoCo's Coulomb grip
    // lets go soon after 150 deg; its later steps, contact-free, would flatter it)
    const double window = mujoco.t150 >= 0.0 && rig.t150 >= 0.0 ? std::min(mujoco.t150, rig.t150) : task.slip_seconds;
    const LoopSpeed mujoco_speed = TimeMujocoPivot(spec, task, force, window, kSpeedSeconds);
    const LoopSpeed rig_speed = TimeRigPivot(task, force, window, kSpeedSeconds);
    std::printf("%.2f F* = %.4f N (speed: the first %.3f s after the release, %.0f s in all)\n", factor, force, window,
                kSpeedSeconds);
    PrintRow("mujoco", mujoco, &mujoco_speed);
    PrintRow("slip rig", rig, &rig_speed);
    PrintRow("ODE", ode, nullptr);
    PrintRow("ODE coulomb", coulomb, nullptr);
    out["grips"].push_back({{"factor", factor},
                            {"force_n", force},
                            {"speed_window_s", window},
                            {"mujoco", RunJson(mujoco, &mujoco_speed)},
                            {"slip_rig", RunJson(rig, &rig_speed)},
                            {"ode", RunJson(ode, nullptr)},
                            {"ode_coulomb", RunJson(coulomb, nullptr)}});
    std::fflush(stdout);
  }
  std::printf("x rt wall / cpu: simulated s per wall-clock / per thread-CPU s of the stepping loop, repeated from the "
              "release\n");
  std::printf("ODE: the rig's pad law (breakaway, rate strengthening, limit surface); ODE coulomb: Coulomb alone "
              "(MuJoCo's law, without its elliptic coupling to the tangential load)\n");

  if (step_benchmarks) {
    int bench_argc = static_cast<int>(bench_args.size());
    benchmark::Initialize(&bench_argc, bench_args.data());
    KeepingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    out["step_us"] = reporter.step_us;
  }
  if (json.is_open()) {
    json << out.dump(2) << "\n";
    if (!json.flush()) {
      std::fprintf(stderr, "slip_bench_peer: %s: cannot write\n", json_file.c_str());
      return 2;
    }
  }
  return 0;
}

}  // namespace
}  // namespace slip

int main(int argc, char** argv) {
  try {
    return slip::Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slip_bench_peer: %s\n", e.what());
    return 2;
  }
}

#include "engine/dpm/dpm_collect.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "controllers/common/free_slip_controller.h"
#include "engine/core/config_error.h"
#include "engine/core/controller_phase.h"
#include "engine/scenario/episode.h"
#include "engine/sim/sim_robot.h"

namespace slip {
namespace {

uint64_t SplitMix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

int Jobs(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// runs fn(i) for i in [0, n) on `jobs` threads, each index exactly once
template <typename Fn>
void ParallelFor(int n, int jobs, Fn fn) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) fn(i);
  };
  std::vector<std::thread> threads;
  for (int k = 1; k < std::min(jobs, n); ++k) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
}

}  // namespace

namespace {

// the accelerometer model on the simulated object, and the truth beside it
class SimLabelSource final : public DpmLabelSource {
 public:
  explicit SimLabelSource(const SimRobot& robot) : robot_(robot) {}
  DpmLabel Read(const Observation&) override {
    const SlipRigTruth& truth = robot_.rig().truth();
    return {truth.label_angle, truth.angle};
  }

 private:
  const SimRobot& robot_;
};

}  // namespace

std::unique_ptr<DpmLabelSource> MakeSimLabelSource(const SimRobot& robot) { return std::make_unique<SimLabelSource>(robot); }

uint64_t DpmDemoSeed(uint64_t seed, int index) { return SplitMix(SplitMix(seed) ^ static_cast<uint64_t>(index)); }

namespace {

// cuts a recording that ended short of 180 deg back to `rest_seconds` after the object came to rest:
// the last frame farther than `rest_angle` from the final angle (`angles`: the ending rule's) is where
// the slip ended
void DropRestBeyond(DpmRecording& r, const std::vector<double>& angles, const DpmRecordConfig& c) {
  DpmDemonstration& d = r.demo;
  const int n = static_cast<int>(angles.size());
  if (c.rest_seconds < 0.0 || n == 0) return;
  int moving = n - 1;
  while (moving > 0 && std::abs(angles[static_cast<size_t>(moving)] - angles.back()) <= c.rest_angle) --moving;
  int keep = n;
  for (int i = moving; i < n; ++i)
    if (d.time[static_cast<size_t>(i)] > d.time[static_cast<size_t>(moving)] + c.rest_seconds + 1e-9) {
      keep = i;
      break;
    }
  if (keep >= n) return;
  const auto cut = static_cast<size_t>(keep);
  d.static_frames.resize(cut);
  d.dynamic_frames.resize(cut);
  d.label_angle.resize(cut);
  d.true_angle.resize(cut);
  d.time.resize(cut);
  r.rest_frames_dropped = n - keep;
}

}  // namespace

DpmRecording RecordDemonstration(RobotInterface& robot, Controller& controller, DpmLabelSource& labels,
                                 const DpmRecordConfig& c, DpmDemonstration info) {
  DpmRecording r;
  r.demo = std::move(info);
  r.demo.time_to_180 = -1.0;
  Episode episode(robot, controller);
  auto fail = [&](const std::string& why) {
    r.failed = true;
    r.failure = why;
    return r;
  };
  const bool running = episode.Start();
  r.demo.baseline = episode.observation().tactile_baseline.s;
  if (episode.failed()) return fail(episode.failure());
  if (!running) return fail("the episode ended before the slope");
  DpmLabel previous = labels.Read(episode.observation());
  double previous_time = episode.observation().time;
  bool sloped = false;
  double t0 = 0.0;
  DpmLabel start;  // label and truth at the slope command, minus the slope
  // stall windows: the first starts once the wrist has turned the slope (at the robot's slope rate,
  // plus two UR cycles)
  double window_start_time = std::abs(c.slope) / robot.Describe().tool_rotation_rate + 0.02, window_start_angle = 0.0;
  bool window_open = false;
  std::vector<double> angles;  // the ending rule's angle at each recorded frame
  for (;;) {
    const bool more = episode.Tick();
    if (episode.failed()) return fail(episode.failure());
    const Observation& obs = episode.observation();
    const DpmLabel now = labels.Read(obs);
    const ControllerPhase phase = controller.Telemetry().phase;
    if (phase == ControllerPhase::kAborted) return fail("the grasp procedure aborted (no valid grasp)");
    if (!sloped && SlopeCommanded(phase)) {
      // commanded on the previous observation: angles from the slip pose on
      sloped = true;
      t0 = previous_time;
      start.label = previous.label - c.slope;
      start.truth = previous.truth - c.slope;
    }
    previous = now;
    previous_time = obs.time;
    if (sloped) {
      const double t = obs.time - t0;
      const double label = now.label - start.label, truth = now.truth - start.truth;
      const double angle = std::isfinite(truth) ? truth : label;  // what ends the recording
      if (obs.tactile_fresh) {
        r.demo.static_frames.push_back(obs.tactile.s);
        r.demo.dynamic_frames.push_back(obs.tactile.d);
        r.demo.label_angle.push_back(label);
        r.demo.true_angle.push_back(truth);
        r.demo.time.push_back(t);
        angles.push_back(angle);
        // the first recorded frame past 180 deg ends the demonstration (it shows the whole turn)
        if (angle >= M_PI) {
          r.demo.time_to_180 = t;
          return r;
        }
      }
      if (t + 1e-9 >= c.max_seconds) {
        DropRestBeyond(r, angles, c);
        return r;
      }
      if (c.stall_seconds > 0.0 && t >= window_start_time) {
        if (window_open && angle - window_start_angle < c.stall_angle) {
          r.stalled = true;
          DropRestBeyond(r, angles, c);
          return r;
        }
        window_open = true;
        window_start_angle = angle;
        window_start_time = t + c.stall_seconds;
      }
    }
    if (!more) break;
  }
  if (!sloped) return fail("the episode ended before the slope");
  DropRestBeyond(r, angles, c);
  return r;
}

DpmRecordConfig RecordConfigOf(const DpmCollectConfig& c) {
  DpmRecordConfig record;
  record.slope = c.slope;
  record.max_seconds = c.max_seconds;
  record.stall_seconds = c.stall_seconds;
  record.rest_seconds = c.rest_seconds;
  return record;
}

DpmDemoSetup SimFreeSlipDemo(const DpmCollectConfig& c, const SimRobotConfig& drawn, int open_units,
                             const std::string& object, uint64_t seed) {
  SimRobotConfig robot = drawn;
  robot.baseline_frames = c.baseline_frames;
  robot.duration = kDpmProcedureBudget + c.max_seconds;
  FreeSlipConfig free;
  free.grasp.open_units = open_units;
  free.grasp.slope = c.slope;
  DpmDemoSetup setup;
  auto sim = std::make_unique<SimRobot>(robot);
  setup.labels = MakeSimLabelSource(*sim);
  setup.robot = std::move(sim);
  setup.controller = std::make_unique<FreeSlipController>(free);
  DpmDemonstration& info = setup.info;
  info.object = object;
  info.opening_units = open_units;
  info.seed = seed;
  info.grasp_offset = robot.rig.grasp_offset;
  info.object_tilt = robot.rig.object_tilt;
  info.friction_scale = robot.rig.friction_scale;
  info.baseline_spread = robot.rig.tactile.counts.baseline_spread;
  return setup;
}

DpmDemoFactory SimDemoFactory(const DpmCollectConfig& c, const std::map<std::string, int>& openings) {
  std::vector<std::string> urdf;
  for (const std::string& o : c.objects) urdf.push_back(ResolveObjectUrdf(o));  // unknown ids throw here
  for (const std::string& o : c.objects)
    if (!openings.count(o)) throw ConfigError("collect: " + o + ": no opening given");
  return [c, urdf, openings](int i) {
    const std::size_t k = static_cast<std::size_t>(i) % c.objects.size();
    const std::string& object = c.objects[k];
    const uint64_t seed = DpmDemoSeed(c.seed, i);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    SimRobotConfig robot;
    SlipRigConfig& rig = robot.rig;
    rig.object_urdf = urdf[k];
    rig.seed = seed;
    rig.grasp_offset = c.grasp_offset_range * u(rng);
    rig.object_tilt = c.tilt_range * u(rng);
    rig.friction_scale = 1.0 + c.friction_range * u(rng);
    rig.tactile.counts.baseline_spread = c.baseline_spread;
    return SimFreeSlipDemo(c, robot, openings.at(object), object, seed);
  };
}

DpmCollectResult CollectDemonstrations(const DpmCollectConfig& c, const DpmDemoFactory& factory,
                                       const DpmCollectProgress& progress) {
  if (c.demos < 1) throw ConfigError("collect: --demos must be at least 1");
  const DpmRecordConfig record = RecordConfigOf(c);
  // each demo its own set-up, stored by index
  std::vector<std::optional<DpmDemonstration>> demos(c.demos);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  ParallelFor(c.demos, Jobs(c.jobs), [&](int i) {
    DpmDemoSetup setup = factory(i);
    DpmRecording r = RecordDemonstration(*setup.robot, *setup.controller, *setup.labels, record, std::move(setup.info));
    setup.robot->Disconnect();
    if (!r.failed) demos[i] = std::move(r.demo);
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress("demos", ++done, c.demos);
    }
  });
  DpmCollectResult result;
  for (auto& d : demos) {
    if (d) {
      result.demos.push_back(std::move(*d));
    } else {
      ++result.skipped;
    }
  }
  return result;
}

}  // namespace slip

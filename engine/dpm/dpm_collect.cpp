#include "engine/dpm/dpm_collect.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "engine/core/config_error.h"
#include "engine/scenario/slip_procedure.h"

namespace slip {
namespace {

constexpr int kGridMaxUnits = 15;       // the paper's grid search: 0..15 units
constexpr double kGridSeconds = 7.0;    // and slips past 90 deg within 7 s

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

// the grid search of all objects at once: tasks ordered by opening, a task skipped once a smaller
// opening of its object has slipped (so the smallest slipping opening is always evaluated)
std::map<std::string, int> GridSearchAll(const std::vector<std::string>& objects, int jobs,
                                         const DpmCollectProgress& progress) {
  const int n_obj = static_cast<int>(objects.size());
  std::vector<std::atomic<int>> found(n_obj);
  for (auto& f : found) f = kGridMaxUnits + 1;
  std::vector<std::string> urdf(n_obj);
  for (int k = 0; k < n_obj; ++k) urdf[k] = ResolveObjectUrdf(objects[k]);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const int tasks = n_obj * (kGridMaxUnits + 1);
  ParallelFor(tasks, jobs, [&](int task) {
    const int k = task % n_obj, n = task / n_obj;
    if (found[k] > n) {
      SlipRigConfig rig;
      rig.object_urdf = urdf[k];
      SlipProcedureConfig p;
      p.opening_units = n;
      p.seconds = kGridSeconds;
      const SlipResult r = RunSlip(rig, p);
      if (!r.failed && r.max_angle > M_PI / 2) {
        int cur = found[k];
        while (n < cur && !found[k].compare_exchange_weak(cur, n)) {
        }
      }
    }
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress("gridsearch", ++done, tasks);
    }
  });
  std::map<std::string, int> openings;
  for (int k = 0; k < n_obj; ++k) {
    if (found[k] > kGridMaxUnits)
      throw ConfigError(objects[k] + ": object: does not slip past 90 deg within 7 s at any opening 0..15");
    openings[objects[k]] = found[k];
  }
  return openings;
}

}  // namespace

uint64_t DpmDemoSeed(uint64_t seed, int index) { return SplitMix(SplitMix(seed) ^ static_cast<uint64_t>(index)); }

DpmCollectResult CollectDemonstrations(const DpmCollectConfig& c, const DpmCollectProgress& progress) {
  if (c.objects.empty()) throw ConfigError("collect: no objects given");
  if (c.demos < 1) throw ConfigError("collect: --demos must be at least 1");
  const int jobs = Jobs(c.jobs);
  DpmCollectResult result;

  // 1. openings: given, or grid-searched with nominal settings
  std::vector<std::string> to_search;
  for (const std::string& o : c.objects) {
    ResolveObjectUrdf(o);  // unknown ids throw here
    auto it = c.openings.find(o);
    if (it != c.openings.end()) {
      result.openings[o] = it->second;
    } else if (std::find(to_search.begin(), to_search.end(), o) == to_search.end()) {
      to_search.push_back(o);
    }
  }
  if (!to_search.empty()) {
    for (const auto& [o, n] : GridSearchAll(to_search, jobs, progress)) result.openings[o] = n;
  }

  // 2. the demos, each its own rig and seed, stored by index
  std::vector<std::optional<DpmDemonstration>> demos(c.demos);
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  ParallelFor(c.demos, jobs, [&](int i) {
    const std::string& object = c.objects[i % c.objects.size()];
    const uint64_t seed = DpmDemoSeed(c.seed, i);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    SlipRigConfig rig;
    rig.object_urdf = ResolveObjectUrdf(object);
    rig.seed = seed;
    rig.grasp_offset = c.grasp_offset_range * u(rng);
    rig.object_tilt = c.tilt_range * u(rng);
    rig.friction_scale = 1.0 + c.friction_range * u(rng);
    rig.tactile.counts.baseline_spread = c.baseline_spread;
    SlipProcedureConfig p;
    p.opening_units = result.openings.at(object);
    p.seconds = c.max_seconds;
    p.stop_past_180 = true;
    p.stall_seconds = c.stall_seconds;
    p.baseline_frames = c.baseline_frames;
    const SlipResult r = RunSlip(rig, p);
    if (!r.failed) {
      DpmDemonstration d;
      d.object = object;
      d.opening_units = p.opening_units;
      d.seed = seed;
      d.grasp_offset = rig.grasp_offset;
      d.object_tilt = rig.object_tilt;
      d.friction_scale = rig.friction_scale;
      d.baseline_spread = c.baseline_spread;
      d.time_to_180 = r.time_to_180;
      d.baseline = r.baseline.s;
      const size_t n = r.samples.size();
      d.static_frames.reserve(n);
      d.dynamic_frames.reserve(n);
      for (const SlipSample& s : r.samples) {
        d.static_frames.push_back(s.frame.s);
        d.dynamic_frames.push_back(s.frame.d);
        d.label_angle.push_back(s.label_angle);
        d.true_angle.push_back(s.angle);
        d.time.push_back(s.time);
      }
      demos[i] = std::move(d);
    }
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress("demos", ++done, c.demos);
    }
  });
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

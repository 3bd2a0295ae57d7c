#pragma once
// The stopping experiment of the paper's Fig. 8 on the simulated robot: per object N seeded trials
// (sensor noise and a small initial tilt from the seed) of each controller, the final offsets
// (final angle - target, positive = overshoot) and their statistics. Beside it the calibrated timed
// baseline: per object a calibration slip on a seed that is no trial seed, its free slip's time to
// the target, then up to four secant steps on close_after_s so that this slip, closed at that
// time, stops on the target. Seeds whose free slip never reaches the target are left out of the
// statistics for every controller (counted). Results do not depend on the thread count.

#include <cmath>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/control_loop.h"
#include "engine/core/controller_registry.h"

namespace slip {

/// One controller as evaluated.
struct StopController {
  std::string label;                        // in the report, e.g. "dpm_stopper l=2"
  std::string name;                         // registry name
  std::vector<std::pair<std::string, std::string>> params;
  bool oracle = false;                      // reads ground truth (a baseline)
};

struct StopObject {
  std::string name;                         // id or the URDF's stem
  std::string urdf;
  int opening = -1;                         // [units]; < 0: found by the grid search
  std::string opening_source;               // where it came from (the caller's word; "gridsearch" here)
  double close_after = -1.0;                // [s] the timed stopper's calibrated time; -1 = not calibrated
  double calibration_time_to_target = -1.0; // [s] the calibration's free slip, from the slope
};

struct StopTrial {
  double offset = 0.0;                      // [rad] final angle - target
  double final_angle = 0.0;                 // [rad]
  double stop_time = -1.0;                  // [s] from the slope; -1 = no stop
  double time_to_target = -1.0;             // [s] from the slope; -1 = never reached
  bool stopped = false;
  bool failed = false;
  std::string failure;
  DeadlineStats deadlines;                  // missed deadlines of the trial's control loop
  double wall = 0.0;                        // [s]
};

struct StopStats {
  double mean = 0.0, std = 0.0, mean_abs = 0.0, max_abs = 0.0;  // offsets [rad]
  int stopped = 0, failed = 0;
  int no_slip = 0;                          // trials left out: no reach of the target without a stop
  DeadlineStats deadlines;                  // summed over every trial, the left-out ones included
};

struct StopEvaluationConfig {
  std::vector<StopObject> objects;
  std::vector<StopController> controllers;
  int trials = 10;                          // per object and controller: seeds seed .. seed + trials - 1
  std::uint64_t seed = 1;
  double target = 90.0 * M_PI / 180.0;      // [rad]
  double tilt_jitter = 2.0 * M_PI / 180.0;  // [rad] seeded initial tilt in +-this
  double settle = 1.0;                      // [s] after the stop before the final angle is read
  double max_duration = 14.0;               // [s] episode limit when nothing stops the object
  int threads = 0;                          // 0 = all cores
};

struct StopEvaluationResult {
  std::vector<StopObject> objects;          // with openings and the timed calibration
  std::vector<char> slips;                  // [object * trials + i]: the seed's free slip reaches the target
  std::vector<StopTrial> trials;            // [(object * controllers + controller) * trials + i]
  std::vector<std::vector<StopStats>> stats;  // [object][controller]
  int threads = 1;
  double wall_seconds = 0.0;                // [s]
};

/// What the evaluation reports as it goes: the batch ("calibrating the timed baseline", "free
/// slips", "trials"), done and total in it.
using StopEvaluationProgress = std::function<void(const std::string& what, int done, int total)>;

/// Runs a batch of `count` independent jobs, each giving a JSON value, and returns the values in
/// index order: on this process's threads (ThreadedStopBatchRunner), or spread over processes in
/// blocks (the CLI's). `what` names the batch: "openings", "calibrating the timed baseline", "trials".
using StopBatchRunner = std::function<std::vector<nlohmann::json>(const std::string& what, int count,
                                                                  const std::function<nlohmann::json(int)>& job)>;
StopBatchRunner ThreadedStopBatchRunner(int threads, const StopEvaluationProgress& progress);

/// A trial as a batch job's value, and back (exactly: doubles round-trip).
nlohmann::json StopTrialToJson(const StopTrial& trial);
StopTrial StopTrialFromJson(const nlohmann::json& json);

/// The timed baseline's calibration seed (trials use seed .. seed + trials - 1).
constexpr std::uint64_t kStopCalibrationSeed = 1000003;

/// Runs the protocol with controllers from `registry` (throws ConfigError for a bad controller,
/// parameter or an object that never slips past 90 deg at any opening).
/// The batches go to `runner` (default: ThreadedStopBatchRunner(config.threads, progress)).
StopEvaluationResult EvaluateStopping(const StopEvaluationConfig& config, const ControllerRegistry& registry,
                                      const StopEvaluationProgress& progress = {}, const StopBatchRunner& runner = {});

/// Statistics over the trials whose seed slips (`slips[i]`); the others are counted, not averaged.
StopStats SummarizeStopTrials(const std::vector<StopTrial>& trials, const std::vector<char>& slips);

/// The controller as its trials on `object` run it: the timed stopper gets the object's calibrated
/// close_after_s unless its parameters give one.
StopController ControllerAsRun(const StopController& controller, const StopObject& object);

}  // namespace slip

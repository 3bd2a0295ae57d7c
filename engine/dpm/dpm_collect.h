#pragma once
// Collecting demonstrations: each one runs the grasp procedure and a free slip (the free_slip
// controller) through the control loop on a robot, and records from the slope on every tactile
// frame with its label (the training target) until the object has turned more than 180 deg.
// The robot is any RobotInterface: a factory makes one set-up per demonstration. In simulation
// (SimDemoFactory; CollectDemonstrationsToFile in dpm_sharded_collect.h runs them in blocks) that is SimRobot with a seeded per-demo variation and
// the accelerometer model as labels; on hardware it is the robot and a recorded label stream.
// Parallel over demos, the result independent of the number of threads.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/controller.h"
#include "engine/core/robot_interface.h"
#include "engine/dpm/dpm_demonstration.h"

namespace slip {

class SimRobot;
struct SimRobotConfig;

constexpr double kDpmProcedureBudget = 6.0;  // [s] robot time allowed a demo before the slope

struct DpmCollectConfig {
  int demos = 200;                          // demonstrations in all, objects taken in turn
  std::vector<std::string> objects{"train_a", "train_b"};
  uint64_t seed = 1;                        // demo i gets its own seed from (seed, i)
  int jobs = 0;                             // worker threads; 0 = all cores
  std::map<std::string, int> openings;      // per object: skip its grid search [units]
  bool drop_objects_that_never_slip = false;  // leave such objects out (a generated pool) instead of failing
  // variation per demonstration (uniform in +-, a sensor's baseline spread fixed)
  // (the slip at the grid-searched opening is marginal by construction: +-1 mm, +-0.5 deg or +-1 %
  //  alone already spread Training B's time to 180 deg over 1.6..4.4 s, and stall some Training A demos)
  double grasp_offset_range = 0.001;        // grasp position along the object [m]
  double tilt_range = 0.5 * M_PI / 180.0;   // initial in-hand angle [rad]
  double friction_range = 0.01;             // relative friction [-]
  double baseline_spread = 15.0;            // per-taxel baseline sigma [counts]
  double max_seconds = 8.0;                 // give up on a demo that has not passed 180 deg by then [s]
  double stall_seconds = 1.0;               // or that turned under 0.5 deg in this long: it sticks [s]
  double rest_seconds = 0.3;                // a demo that ends short of 180 deg keeps this much at rest
                                            // (DpmRecordConfig::rest_seconds; < 0: all of it) [s]
  int baseline_frames = 10;                 // open-gripper frames averaged into the baseline
  double slope = 10.0 * M_PI / 180.0;       // the procedure's initial slope [rad]: labels start there
};

/// One label: the object's angle about the grasp axis in the grasp [rad], from any fixed zero (the
/// recorder measures from the slope), and the true angle [rad] where it is known (NaN on hardware).
struct DpmLabel {
  double label = 0.0;
  double truth = std::numeric_limits<double>::quiet_NaN();
};

/// The training target beside the tactile frames: the accelerometer model in simulation, a
/// recorded label stream on hardware. Read once per control tick, after the robot's read.
class DpmLabelSource {
 public:
  virtual ~DpmLabelSource() = default;
  virtual DpmLabel Read(const Observation& obs) = 0;
};

/// What one demonstration runs on (from the factory).
struct DpmDemoSetup {
  std::unique_ptr<RobotInterface> robot;
  std::unique_ptr<Controller> controller;   // the grasp procedure with its opening, then a free slip
  std::unique_ptr<DpmLabelSource> labels;
  DpmDemonstration info;                    // object, opening, seed and the varied settings (no frames)
};

/// Makes demonstration `index`'s set-up; called from worker threads (once per index).
using DpmDemoFactory = std::function<DpmDemoSetup(int index)>;

/// How a recording ends.
struct DpmRecordConfig {
  double slope = 10.0 * M_PI / 180.0;       // the controller's initial slope [rad]
  double max_seconds = 8.0;                 // after the slope [s]
  double stall_seconds = 1.0;               // > 0: end once the angle grew less than stall_angle in this
                                            // long, from the slope's end (it sticks) [s]
  double stall_angle = 0.5 * M_PI / 180.0;  // [rad]
  // A demonstration that ends short of 180 deg (stalled or out of time) keeps this much of the object at
  // rest, and no more: the paper's demonstrations end with the slip, at 180 deg, so a still grasp is no
  // training sample there. At rest: within rest_angle of where it stopped. < 0: keep everything [s]
  double rest_seconds = 0.3;
  double rest_angle = 1.0 * M_PI / 180.0;   // [rad]
};

struct DpmRecording {
  DpmDemonstration demo;                    // the set-up's info with the frames, labels and baseline
  bool failed = false;                      // the robot failed or the grasp procedure aborted
  std::string failure;
  bool stalled = false;
  int rest_frames_dropped = 0;              // frames of the object at rest cut from the end (rest_seconds)
};

/// Records one demonstration: runs `controller` on `robot` through the control loop (connecting
/// it); from the tick the controller reports the slope commanded (its telemetry phase) on, every
/// fresh frame with its label, angles relative to the slip pose (the slope's value at the command
/// minus the slope: a sticking object reads the slope, as the paper's accelerometer did), until the
/// angle passes 180 deg (the true one where known, else the label), it stalls or max_seconds pass; a
/// recording that ends short of 180 deg keeps config.rest_seconds of the object at rest.
DpmRecording RecordDemonstration(RobotInterface& robot, Controller& controller, DpmLabelSource& labels,
                                 const DpmRecordConfig& config, DpmDemonstration info = {});

/// How collect's recordings end: its slope, max_seconds, stall_seconds and rest_seconds.
DpmRecordConfig RecordConfigOf(const DpmCollectConfig& config);

/// What collect reports as it goes: phase "gridsearch" or "demos", done and total in that phase.
using DpmCollectProgress = std::function<void(const std::string& phase, int done, int total)>;

struct DpmCollectResult {
  std::map<std::string, int> openings;      // per object [units] (grid-searched or given)
  std::vector<DpmDemonstration> demos;      // in demo order
  int skipped = 0;                          // demos that failed (left out, with a warning)
};

/// Any robot: config.demos set-ups from `factory`, recorded in parallel (config.jobs threads) with
/// config's slope, max_seconds and stall_seconds.
DpmCollectResult CollectDemonstrations(const DpmCollectConfig& config, const DpmDemoFactory& factory,
                                       const DpmCollectProgress& progress = {});

/// The simulated set-ups: demo i on config.objects[i % n] at its opening, seeded with DpmDemoSeed,
/// the grasp offset, initial tilt and friction varied, the accelerometer model as labels.
DpmDemoFactory SimDemoFactory(const DpmCollectConfig& config, const std::map<std::string, int>& openings);

/// One simulated demonstration: SimRobot on `robot` (its rig drawn by the caller; baseline frames and
/// duration from `config`), the free slip at `open_units` with `config`'s slope, the accelerometer
/// model as labels, and the record of the rig's draws under the name `object`.
DpmDemoSetup SimFreeSlipDemo(const DpmCollectConfig& config, const SimRobotConfig& robot, int open_units,
                             const std::string& object, uint64_t seed);

/// The accelerometer model on a simulated robot's object as labels, its true angle beside them.
std::unique_ptr<DpmLabelSource> MakeSimLabelSource(const SimRobot& robot);

/// The seed of demo `index` under collect seed `seed` (splitmix64 of both).
uint64_t DpmDemoSeed(uint64_t seed, int index);

}  // namespace slip

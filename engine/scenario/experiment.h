#pragma once
// A controlled experiment on the simulated robot, one control tick at a time: an Episode of SimRobot
// and a controller from the registry, watched by the recorder and metrics (ground truth stays here,
// out of the controller's reach).
//
// Angles in records and metrics: the object's tilt about the grasp axis from its orientation at the
// start of the episode, in the world (in-hand angle + the tool's rotation about the grasp axis), so
// a stuck object after the 10 deg initial slope reads 10 deg, as the paper's accelerometer did.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/control_loop.h"
#include "engine/core/controller_registry.h"
#include "engine/core/fault_injecting_robot.h"
#include "engine/scenario/episode.h"
#include "engine/sim/sim_robot.h"

namespace slip {

/// A scene's timed event; its target is also the metrics' goal from then on.
using ExperimentEvent = EpisodeEvent;

struct ExperimentConfig {
  SimRobotConfig robot;
  std::string controller;                  // registry name
  ControllerParams params;                 // its parameters
  double target = 90.0 * M_PI / 180.0;     // [rad] the goal angle the offset is measured from
  std::vector<ExperimentEvent> events;     // in time order
  std::optional<FaultPlan> faults;         // injected between the robot and the loop; none = the plain robot
};

/// One control tick of record (ground truth and what the controller published).
struct ExperimentSample {
  double time = 0.0;                       // [s] episode time
  double angle = 0.0;                      // [rad] world tilt about the grasp axis (see above)
  double in_hand_angle = 0.0;              // [rad] relative to the gripper, from the start
  double tool_rotation = 0.0;              // [rad] about the grasp axis, from the TCP pose
  double estimate = 0.0;                   // [rad] the controller's estimate (NaN if none)
  double prediction_last = 0.0;            // [rad] its prediction at the last horizon step (NaN if none)
  std::array<double, 2> normal_force{};    // [N] per pad
  std::uint8_t gripper_position = 0;       // gPO
  ControllerPhase phase = ControllerPhase::kNone;  // the controller's, after its step
};

struct ExperimentMetrics {
  std::string controller;
  bool oracle = false;                     // the controller read ground truth (a baseline)
  bool failed = false;
  std::string failure;
  double duration = 0.0;                   // [s] simulated
  double final_angle = 0.0;                // [rad] at the end
  double offset = 0.0;                     // [rad] final_angle - target (positive = overshoot)
  double max_angle = 0.0;                  // [rad]
  double target = 0.0;                     // [rad] the goal at the end (events may change it)
  double stop_time = -1.0;                 // [s] when the controller commanded the stop; -1 = never
  double slip_start_time = -1.0;           // [s] first tick in the controller's "slope" or "slip" phase
                                           // (the initial slope was commanded); -1 = never
  double max_tool_rotation = 0.0;          // [rad] |tool rotation| reached
  double max_orientation_drift = 0.0;      // [rad] max |angle - its value at the reference| from then on
                                           // (the keep-orientation metric); the reference: the start of
                                           // the controller's "hold" phase, else the tool turning 1 deg
  double orientation_turn = 0.0;           // [rad] max |tool rotation - its value at that reference|
  std::int64_t ticks = 0;
  LatencySummary step_latency;             // controller Step wall time
  DeadlineStats deadlines;                 // missed deadlines of the control loop
  SafetyFilterStats safety;                // what the safety filter changed
  double wall_seconds = 0.0;               // [s] wall time of the run
};

class Experiment final : private EpisodeObserver {
 public:
  /// Builds the robot and the controller (throws ConfigError on bad settings or parameters).
  Experiment(const ExperimentConfig& config, const ControllerRegistry& registry);
  ~Experiment() override;

  /// Connects the robot and starts the loop; called by the constructor, again after Reset.
  void Reset(uint64_t seed);
  /// One control tick (read -> step -> filter -> write); false once the episode is over.
  bool StepControl();
  bool finished() const { return finished_; }
  /// Runs to the end; `progress` (optional) gets the fraction done.
  ExperimentMetrics Run(const std::function<void(double)>& progress = {});

  /// Swaps the running controller between ticks (throws ConfigError like the constructor).
  void SwapController(const std::string& name, const ControllerParams& params);

  const ExperimentConfig& config() const { return config_; }
  const SimRobot& robot() const { return *robot_; }
  const SlipRig& rig() const { return robot_->rig(); }
  const Controller& controller() const { return *controller_; }
  /// The running controller, for its own side channels between ticks (the keyboard controller's
  /// thread-safe event queue); never for stepping it.
  Controller& controller() { return *controller_; }
  const Observation& observation() const { return episode_->observation(); }
  const Episode& episode() const { return *episode_; }
  const std::vector<ExperimentSample>& record() const { return record_; }
  double time() const { return robot_->time(); }
  ExperimentMetrics Metrics() const;

 private:
  void Observe(const Observation& obs, const Controller& controller) override;  // records one tick
  void Record(const Observation& obs, const Controller& controller);
  void NoteFailure();

  ExperimentConfig config_;
  const ControllerRegistry& registry_;
  std::unique_ptr<SimRobot> robot_;
  std::unique_ptr<FaultInjectingRobot> faulty_;  // wraps robot_ when the config has faults
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Episode> episode_;
  std::vector<ExperimentSample> record_;
  double angle0_ = 0.0;                    // truth angle at the start [rad]
  bool finished_ = false;
  std::string failure_;                    // the world's reason when the episode failed
};

}  // namespace slip

#pragma once
// One episode of every run, simulated or real: a RobotInterface, a Controller and timed events,
// through engine/core's ControlLoop (read -> step -> safety filter -> write). Recorders and
// metrics that need more than the observations (the simulator's ground truth) watch from outside
// as EpisodeObservers; nothing they see reaches the controller. Needs engine/core only.

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/control_loop.h"
#include "engine/core/controller.h"
#include "engine/core/robot_interface.h"

namespace slip {

/// A change at a time of the episode (a scene's `events:`), applied between ticks.
struct EpisodeEvent {
  double time = 0.0;                           ///< [s] episode time
  std::optional<double> target;                ///< [rad] new goal: the controller's target_deg
  std::map<std::string, std::string> params;   ///< controller parameters changed while running
                                               ///< (Controller::SetParameter; no reset)
};

/// Watches an episode: called after the first read and after every tick.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  /// `obs`: the latest observation (the controller steps on it next); `controller`: the running one.
  virtual void Observe(const Observation& obs, const Controller& controller) = 0;
};

class Episode {
 public:
  /// `events` in time order; `target` [rad] the goal they may change (NaN: none). The robot and the
  /// controller must outlive the episode.
  Episode(RobotInterface& robot, Controller& controller, std::vector<EpisodeEvent> events = {},
          double target = std::nan(""));
  ~Episode();

  /// Watched from the next call on (Start included); must outlive the episode.
  void AddObserver(EpisodeObserver& observer);
  /// Connects the robot (may throw ConfigError), reads the first observation and resets the
  /// controller with it; false when the episode is over at once. The robot stays connected
  /// afterwards: its owner disconnects it.
  bool Start();
  /// The events due, one control tick, the observers; false once the episode is over.
  bool Tick();
  /// Replaces the controller between ticks (reset with the latest observation).
  void SwapController(Controller& controller);

  bool started() const { return loop_ != nullptr; }
  bool finished() const { return finished_; }
  bool failed() const { return failed_; }
  /// One line: why it failed ("" while it did not).
  const std::string& failure() const { return failure_; }
  double time() const { return loop_ ? loop_->observation().time : 0.0; }  ///< [s] robot clock
  double target() const { return target_; }                                ///< [rad] current goal
  const Observation& observation() const;
  const ControlLoop& loop() const { return *loop_; }
  Controller& controller() const { return *controller_; }
  std::int64_t ticks() const { return loop_ ? loop_->ticks() : 0; }
  double wall_seconds() const { return wall_seconds_; }  ///< [s] spent in Start and Tick

 private:
  void End(IoStatus status);
  void ApplyEvents();
  void Notify();

  RobotInterface& robot_;
  Controller* controller_;
  std::vector<EpisodeEvent> events_;
  std::vector<EpisodeObserver*> observers_;
  std::unique_ptr<ControlLoop> loop_;
  double target_;
  std::size_t next_event_ = 0;
  bool finished_ = false;
  bool failed_ = false;
  std::string failure_;
  double wall_seconds_ = 0.0;
};

}  // namespace slip

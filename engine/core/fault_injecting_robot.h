#pragma once
// A RobotInterface that wraps any other one and injects the faults a real cell has: the robot state
// going stale (RTDE packets stop), tactile frames dropped, a protective stop, a gripper fault. It
// changes only what the wrapped robot reports (and, after a stop or fault, what it is sent), so the
// control loop's safety behaviour can be run against SimRobot, or a rehearsal on hardware, unchanged.
//
//   SimRobot sim(config);
//   FaultPlan plan;
//   plan.protective_stop_at = 2.0;
//   FaultInjectingRobot robot(sim, plan);  // then ControlLoop loop(robot) as usual

#include <cstdint>
#include <limits>
#include <memory>
#include <utility>

#include "engine/core/robot_interface.h"

namespace slip {

/// When faults start, in the wrapped robot's clock (Observation::time) [s]; negative = never.
struct FaultPlan {
  double stale_state_at = -1.0;     ///< [s] from the first read at or after it, Read repeats the last
                                    ///< observation before it (time stops, no fresh tactile frame)
  int stale_state_reads = std::numeric_limits<int>::max();  ///< for this many reads, then it recovers
  double drop_tactile_at = -1.0;    ///< [s] from then on tactile frames are dropped: the latest frame
                                    ///< before it is held and tactile_fresh stays false
  int drop_tactile_reads = std::numeric_limits<int>::max();  ///< for this many reads
  double protective_stop_at = -1.0;  ///< [s] the arm stops itself: protective_stop is set from then
                                     ///< on and arm commands are dropped (as on a UR until it is cleared)
  double gripper_fault_at = -1.0;   ///< [s] gFLT becomes `gripper_fault` from then on and gripper
                                    ///< writes are dropped
  std::uint8_t gripper_fault = 0x0E;  ///< gFLT code (0x0E: overcurrent)
};

class FaultInjectingRobot final : public RobotInterface {
 public:
  /// `robot` must outlive this wrapper.
  FaultInjectingRobot(RobotInterface& robot, const FaultPlan& plan) : robot_(robot), plan_(plan) {}
  /// Owns the wrapped robot.
  FaultInjectingRobot(std::unique_ptr<RobotInterface> robot, const FaultPlan& plan)
      : owned_(std::move(robot)), robot_(*owned_), plan_(plan) {}

  RobotDescription Describe() const override { return robot_.Describe(); }
  /// Connects the wrapped robot and rewinds the plan.
  void Connect() override;
  void Disconnect() noexcept override { robot_.Disconnect(); }
  IoStatus Read(Observation& obs) noexcept override;
  IoStatus Write(const Command& cmd) noexcept override;
  const char* failure_reason() const noexcept override { return robot_.failure_reason(); }
  bool real_time() const noexcept override { return robot_.real_time(); }

  const FaultPlan& plan() const { return plan_; }

 private:
  static bool Due(double at, double t) { return at >= 0.0 && t + 1e-12 >= at; }

  std::unique_ptr<RobotInterface> owned_;  // empty when wrapping a robot owned elsewhere
  RobotInterface& robot_;
  FaultPlan plan_;
  Observation last_;                // the latest observation passed on unchanged
  TactileFrame held_frame_;         // the latest tactile frame passed on
  IoStatus ended_ = IoStatus::kOk;  // the wrapped robot's kFinished or kFailed, once returned
  bool have_last_ = false;
  int stale_reads_ = 0;             // reads served stale so far
  int dropped_reads_ = 0;           // reads with the tactile frame dropped so far
  bool stopped_ = false;            // protective stop in effect
  bool gripper_faulted_ = false;
};

}  // namespace slip

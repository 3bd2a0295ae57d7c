#pragma once
// The simulated cell behind `slipsim serve`: a SimRobot stepped one UR control cycle per request, seen
// as the devices show themselves on their protocols (an RTDE state package, the 2F-85's status
// registers, the fingertips' frame), and the requests those protocols carry (the control program's
// servoj / hold / stop, the gripper's request registers) turned into SimRobot commands. A cycle ends
// where the rig's arm servo takes its next target (the rig's UR cycle), so a servoj target that
// answers a state package is the one the arm takes at that cycle, as on the robot; the first cycle
// after Connect is shorter where the episode does not start on a UR cycle. Ground truth (the
// object's angle) stays here, for the summary at exit; nothing of it is published.

#include <array>
#include <cstdint>
#include <string>

#include "engine/hardware/hardware_links.h"
#include "engine/sim/sim_robot.h"

namespace slip::cli {

/// What the simulated cell was asked and what it did, for `--truth-json`.
struct SimCellSummary {
  double duration = 0.0;            ///< [s] simulated since Connect
  std::int64_t ticks = 0;           ///< UR control cycles stepped
  double final_angle = 0.0;         ///< [rad] world tilt about the grasp axis from the start (as `run`)
  double max_angle = 0.0;           ///< [rad]
  double final_tool_rotation = 0.0; ///< [rad]
  std::uint64_t motion_requests = 0;   ///< servoj requests applied
  std::uint64_t stop_requests = 0;     ///< stopj requests
  std::uint64_t gripper_requests = 0;  ///< gripper request changes applied
  bool arm_stopped = false;         ///< the arm was told to stop (stopj, a watchdog) and stays stopped
  bool gripper_closed = false;      ///< the latest position request is 255 (fully closed)
  std::uint8_t gripper_position = 0;  ///< gPO at the end
  bool failed = false;
  std::string failure;
};

class SimCell {
 public:
  explicit SimCell(const SimRobotConfig& config);

  /// Builds the simulated robot and reads the state at Connect (time 0).
  void Connect();
  /// One UR control cycle: applies the requests (the gripper's when `gripper_changed`), then the
  /// physics advances to the next UR cycle. False once the simulated episode ended (time used up or
  /// physics failed).
  bool Tick(hw::UrMotion motion, const std::array<double, 6>& q, bool gripper_changed,
            const hw::RobotiqGripperRequest& gripper);
  /// The arm stops where it is and stays stopped (a stopj, or the control program's watchdog).
  void StopArm();

  /// The state package of the current cycle (timestamp = clock() [s]; program_state as given).
  hw::UrArmState ArmState(std::int32_t program_state) const;
  const RobotiqGripperStatus& gripper_status() const { return obs_.gripper; }
  const TactileFrame& tactile_frame() const { return obs_.tactile; }
  /// A new tactile frame came within the current cycle.
  bool tactile_fresh() const { return fresh_; }
  double time() const { return obs_.time; }  ///< [s] since Connect
  /// [s] the clock the state packages carry: time() + the offset (a cell that takes over from another
  /// continues its clock)
  double clock() const { return clock_offset_ + obs_.time; }
  void SetClockOffset(double offset) { clock_offset_ = offset; }
  bool ended() const { return ended_; }
  const SimRobot& robot() const { return robot_; }
  SimCellSummary Summary() const;

 private:
  void Record();

  SimRobot robot_;                   // stepped one physics step per Read
  Observation obs_;
  bool fresh_ = false;               // a tactile frame came within the current cycle
  std::array<double, 6> target_{};   // [rad] the latest servoj target
  hw::RobotiqGripperRequest request_;
  bool have_request_ = false;
  double angle0_ = 0.0;              // [rad] truth at tick 0
  double clock_offset_ = 0.0;        // [s]
  SimCellSummary summary_;
  bool ended_ = false;
};

/// The summary as JSON text (angles in degrees).
std::string SimCellSummaryJson(const SimCellSummary& s);

}  // namespace slip::cli

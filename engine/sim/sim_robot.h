#pragma once
// The simulated robot behind the control loop: the slip rig seen through a UR control box and a
// 2F-85, i.e. what RTDE, the gripper registers and the tactile stream give (one loop for sim and real:
// engine/README.md, "Conventions"). The robot-side semantics
// are engine/core's, as a hardware robot would use them: the open-gripper baseline
// (TactileBaseline), the tool rotation measured from the TCP pose and kToolRotation turned into
// servoj targets (grasp_frame.h, ToolRotationServo); the rig itself sees only joint targets and
// gripper registers.
//
// Latency in the loop (defaults documented in scenes/README.md):
// - tactile frames arrive at the sensor's frame rate (100 Hz) and the controller sees the latest one;
// - arm commands are latched at the UR control cycle (8 ms on a CB3) and limited in speed/acceleration;
// - gripper register writes take effect after the gripper's command latency (8 ms);
// - the fingers close at the commanded speed register (20..150 mm/s), not instantly.

#include <memory>
#include <vector>

#include "engine/core/robot_interface.h"
#include "engine/core/tactile_baseline.h"
#include "engine/sim/slip_rig.h"
#include "engine/sim/tool_rotation_drive.h"

namespace slip {

struct SimRobotConfig {
  SlipRigConfig rig;                     // world, object, gripper latency, UR cycle, tactile settings, seed
  double tick_rate_hz = 100.0;           // Read() returns every 1 / tick_rate_hz [s]; dt must divide it
  double duration = 10.0;                // [s] episode length after Connect; then Read() says kFinished
  int baseline_frames = 5;               // tactile frames averaged into the open-gripper baseline at Connect
  double release_after_grasp = 0.3;      // [s] the person lets go this long after gOBJ reports an object
  bool oracle = false;                   // fill Observation::oracle (ground truth) for the oracle baseline
};

class SimRobot final : public RobotInterface {
 public:
  /// Reads the arm's and gripper's URDFs for Describe. Throws ConfigError when the physics step does
  /// not divide the tick period exactly, baseline_frames < 1 or a URDF does not load.
  explicit SimRobot(const SimRobotConfig& config);
  ~SimRobot() override;

  /// Joint limits and speed from the arm's URDF, the grasp frame from the gripper's pad frames (once
  /// connected: the built rig's, equal within rounding), the rates of the config.
  RobotDescription Describe() const override;
  /// Builds the rig (loads the models; may throw ConfigError) and captures the baseline from the first
  /// baseline_frames frames with the fingers open (no contact force yet).
  void Connect() override;
  void Disconnect() noexcept override;
  /// After kFinished or kFailed, Read and Write return it again and leave the rig as it is.
  IoStatus Read(Observation& obs) noexcept override;
  IoStatus Write(const Command& cmd) noexcept override;
  /// "not connected", or the physics' failure ("t = ... s: runaway linear speed ...").
  const char* failure_reason() const noexcept override;
  bool real_time() const noexcept override { return false; }

  /// The rig, for recorders, metrics and rendering (ground truth included: never for controllers).
  const SlipRig& rig() const { return *rig_; }
  SlipRig& rig() { return *rig_; }
  bool connected() const { return rig_ != nullptr; }
  /// Episode time [s] since Connect finished (the controller's clock).
  double time() const;
  const SimRobotConfig& config() const { return config_; }
  /// True once the simulated person has let go of the object.
  bool released() const { return released_; }
  /// The frames the baseline averaged at Connect, in order (the last is the first Read's frame).
  const std::vector<TactileFrame>& baseline_frames() const { return baseline_frames_; }

 private:
  void Fill(Observation& obs) const;

  SimRobotConfig config_;
  RobotDescription description_;         // before Connect
  std::unique_ptr<SlipRig> rig_;
  std::unique_ptr<ToolRotationDrive> drive_;
  int steps_per_tick_ = 1;
  double t0_ = 0.0;                      // rig time at the end of Connect [s]
  TactileBaseline baseline_;
  std::vector<TactileFrame> baseline_frames_;
  bool fresh_ = false;
  bool first_read_ = true;
  IoStatus ended_ = IoStatus::kOk;       // kFinished or kFailed once Read or Write returned it
  const char* reason_ = "";
  bool released_ = false;
  double grasp_seen_since_ = -1.0;       // rig time gOBJ first reported an object [s]
  Eigen::Matrix3d R_BT_start_ = Eigen::Matrix3d::Identity();
};

}  // namespace slip

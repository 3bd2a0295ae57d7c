#pragma once
// The simulated robot behind the control loop: the slip rig seen through a UR control box and a
// 2F-85, i.e. what RTDE, the gripper registers and the tactile stream give (DESIGN.md principle 2).
//
// Latency in the loop (defaults documented in scenes/README.md):
// - tactile frames arrive at the sensor's frame rate (100 Hz) and the controller sees the latest one;
// - arm commands are latched at the UR control cycle (8 ms on a CB3) and limited in speed/acceleration;
// - gripper register writes take effect after the gripper's command latency (8 ms);
// - the fingers close at the commanded speed register (20..150 mm/s), not instantly.

#include <memory>

#include "engine/core/robot_interface.h"
#include "engine/sim/slip_rig.h"

namespace slip {

struct SimRobotConfig {
  SlipRigConfig rig;                     // world, object, gripper latency, UR cycle, tactile settings, seed
  double tick_rate_hz = 100.0;           // Read() returns every 1 / tick_rate_hz [s]; dt must divide it
  double duration = 10.0;                // [s] episode length after Connect; then Read() says kFinished
  double baseline_time = 0.05;           // [s] frames averaged into the open-gripper baseline at Connect
  double release_after_grasp = 0.3;      // [s] the person lets go this long after gOBJ reports an object
  bool oracle = false;                   // fill Observation::oracle (ground truth) for the oracle baseline
};

class SimRobot final : public RobotInterface {
 public:
  /// Throws ConfigError when the physics step does not divide the tick period exactly.
  explicit SimRobot(const SimRobotConfig& config);
  ~SimRobot() override;

  RobotDescription Describe() const override;
  /// Builds the rig (loads the models; may throw ConfigError) and captures the baseline frame.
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

 private:
  void Fill(Observation& obs) const;
  double ToolRotation(const Eigen::Matrix3d& R_BT) const;  // [rad], R_BT: tool0 in the arm base

  SimRobotConfig config_;
  std::unique_ptr<SlipRig> rig_;
  int steps_per_tick_ = 1;
  double t0_ = 0.0;                      // rig time at the end of Connect [s]
  TactileFrame baseline_;
  bool fresh_ = false;
  bool first_read_ = true;
  IoStatus ended_ = IoStatus::kOk;       // kFinished or kFailed once Read or Write returned it
  const char* reason_ = "";
  bool released_ = false;
  double grasp_seen_since_ = -1.0;       // rig time gOBJ first reported an object [s]
  Eigen::Matrix3d R_BT_start_ = Eigen::Matrix3d::Identity();
};

}  // namespace slip

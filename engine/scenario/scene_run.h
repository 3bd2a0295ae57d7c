#pragma once
// Builds a world from a SceneConfig and runs it headless: arm servo at the UR cycle, the
// gripper squeezing with its force limit, objects placed in the grasp.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/scenario/scene_config.h"
#include "engine/sim/arm_servo.h"
#include "engine/sim/world.h"

namespace slip {

struct ObjectReport {
  std::string name;
  Eigen::Vector3d final_position_W = Eigen::Vector3d::Zero();  // COM [m]
  double slip_distance = 0.0;       // grasp frame origin moved relative to the pads [m]
  double rotation_in_grasp = 0.0;   // rotation relative to the pads since the start [rad]
  double pad_normal_force[2] = {0.0, 0.0};  // last step, per pad [N]
};

struct RunSummary {
  std::string scene;
  uint64_t seed = 0;
  double sim_time = 0.0;            // [s]
  int64_t steps = 0;
  double wall_time = 0.0;           // [s]
  double real_time_factor = 0.0;    // sim_time / wall_time
  bool failed = false;
  std::string failure;
  std::vector<double> final_joints; // arm joints [rad]
  double max_tracking_error = 0.0;  // arm |q - q_ref| over the run [rad]
  std::vector<ObjectReport> objects;
  uint64_t trajectory_hash = 0;     // FNV-1a over every body pose each step (bit-exact)
};

class SceneRun {
 public:
  explicit SceneRun(const SceneConfig& config);
  ~SceneRun();

  /// One physics step (servo reference, motors, world step, bookkeeping).
  StepStatus Step();
  /// Runs until the scene's duration or a failure and summarises.
  RunSummary Run();

  World& world() { return *world_; }
  const SceneConfig& config() const { return config_; }
  int robot_body() const { return robot_body_; }
  const std::vector<int>& object_bodies() const { return object_bodies_; }
  ArmServo* arm_servo() { return servo_.get(); }

 private:
  Eigen::Isometry3d PadMidFrame() const;
  void PlaceInGrasp(int body, const ObjectConfig& object);
  void HashState();

  SceneConfig config_;
  std::unique_ptr<World> world_;
  std::unique_ptr<ArmServo> servo_;
  int robot_body_ = -1;
  std::vector<int> arm_joints_;       // movable indices of the arm joints
  int finger_joint_ = -1;             // movable index of the actuated finger joint
  double finger_force_share_ = 1.0;   // finger servo force / per-finger grip force [-]
  int pad_links_[2] = {-1, -1};
  std::vector<int> object_bodies_;
  std::vector<Eigen::Isometry3d> X_pads_object0_;  // grasp frame relative to the pad frame at start
  double max_tracking_error_ = 0.0;
  uint64_t hash_ = 1469598103934665603ull;
};

}  // namespace slip

#include "engine/sim/sim_robot.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/config_error.h"
#include "engine/core/grasp_frame.h"

namespace slip {

SimRobot::SimRobot(const SimRobotConfig& config) : config_(config), baseline_(std::max(1, config.baseline_frames)) {
  const double period = 1.0 / config_.tick_rate_hz;
  const double ratio = period / config_.rig.world.dt;
  steps_per_tick_ = static_cast<int>(std::llround(ratio));
  if (!(config_.tick_rate_hz > 0.0) || steps_per_tick_ < 1 || std::abs(ratio - steps_per_tick_) > 1e-9)
    throw ConfigError("control rate " + std::to_string(config_.tick_rate_hz) + " Hz: the physics step (" +
                      std::to_string(config_.rig.world.dt * 1e3) + " ms) must divide the control period exactly");
  if (config_.baseline_frames < 1)
    throw ConfigError("tactile baseline: " + std::to_string(config_.baseline_frames) + " frames: needs at least one");
  description_ = DescribeSlipRig(config_.rig);
  description_.tick_rate_hz = config_.tick_rate_hz;
}

SimRobot::~SimRobot() = default;

RobotDescription SimRobot::Describe() const {
  if (!rig_) return description_;
  RobotDescription d = rig_->description();
  d.tick_rate_hz = config_.tick_rate_hz;
  return d;
}

void SimRobot::Connect() {
  drive_.reset();
  rig_ = std::make_unique<SlipRig>(config_.rig);
  // a person holds the object between the open fingers: the baseline takes the first frames (the
  // physics step's frames come at the frame rate; a failed step ends the collection, Read then fails)
  rig_->HoldObject(true);
  baseline_.Reset();
  baseline_frames_.clear();
  const double frame_period = 1.0 / config_.rig.tactile.frame_rate_hz;
  const int max_steps = static_cast<int>(std::ceil((config_.baseline_frames + 1) * frame_period / config_.rig.world.dt));
  for (int i = 0; i < max_steps && !baseline_.ready(); ++i) {
    if (rig_->Step() == StepStatus::kFailed) break;
    if (rig_->tactile().FrameReady()) {
      baseline_.Add(rig_->tactile().frame());
      baseline_frames_.push_back(rig_->tactile().frame());
    }
  }
  t0_ = rig_->time();
  first_read_ = true;
  released_ = false;
  grasp_seen_since_ = -1.0;
  ended_ = IoStatus::kOk;
  reason_ = "";
  R_BT_start_ = rig_->kinematics().Forward(Eigen::Map<const JointVector>(rig_->arm_joints().data())).linear();
  drive_ = std::make_unique<ToolRotationDrive>(*rig_);
}

void SimRobot::Disconnect() noexcept {
  drive_.reset();
  rig_.reset();
}

const char* SimRobot::failure_reason() const noexcept {
  if (reason_[0] == '\0' && ended_ == IoStatus::kFailed && rig_) return rig_->world().failure().c_str();
  return reason_;
}

double SimRobot::time() const { return rig_ ? rig_->time() - t0_ : 0.0; }

void SimRobot::Fill(Observation& obs) const {
  obs.time = time();
  const std::vector<double>& q = rig_->arm_joints();
  const std::vector<double>& qd = rig_->arm_joint_velocities();
  for (int j = 0; j < kArmJoints; ++j) {
    obs.joint_positions[j] = q[j];
    obs.joint_velocities[j] = qd[j];
  }
  obs.X_BT = rig_->kinematics().Forward(Eigen::Map<const JointVector>(q.data()));
  obs.tool_rotation = ToolRotationAboutGraspAxis(R_BT_start_, obs.X_BT.linear(), rig_->X_tool_pads());
  obs.gripper = rig_->gripper_status();
  obs.tactile = rig_->tactile().frame();
  obs.tactile_fresh = fresh_;
  obs.tactile_baseline = baseline_.baseline();
  obs.protective_stop = false;
  obs.oracle = OracleChannel{};
  if (config_.oracle) obs.oracle.in_hand_angle = rig_->truth().angle;
}

IoStatus SimRobot::Read(Observation& obs) noexcept {
  if (!rig_) {
    reason_ = "SimRobot: not connected";
    return IoStatus::kFailed;
  }
  if (ended_ != IoStatus::kOk) return ended_;
  if (!baseline_.ready()) {
    reason_ = "SimRobot: no open-gripper tactile baseline could be collected";
    return ended_ = IoStatus::kFailed;
  }
  // advance the physics to the next tick; the person lets go once the gripper holds the object
  fresh_ = first_read_;
  const int steps = first_read_ ? 0 : steps_per_tick_;  // the first read returns the state at Connect
  first_read_ = false;
  for (int i = 0; i < steps; ++i) {
    if (drive_->Step() == StepStatus::kFailed) return ended_ = IoStatus::kFailed;
    fresh_ = fresh_ || rig_->tactile().FrameReady();
    if (!released_) {
      const bool holding = rig_->gripper_status().g_obj == static_cast<uint8_t>(GripperObjectStatus::kStoppedClosing);
      if (holding && grasp_seen_since_ < 0.0) grasp_seen_since_ = rig_->time();
      if (holding && rig_->time() - grasp_seen_since_ + 1e-12 >= config_.release_after_grasp) {
        rig_->HoldObject(false);
        released_ = true;
      }
    }
  }
  Fill(obs);
  if (time() + 1e-12 >= config_.duration) ended_ = IoStatus::kFinished;
  return ended_;
}

IoStatus SimRobot::Write(const Command& cmd) noexcept {
  if (!rig_) {
    reason_ = "SimRobot: not connected";
    return IoStatus::kFailed;
  }
  if (ended_ != IoStatus::kOk) return ended_;
  switch (cmd.arm_mode) {
    case ArmMode::kHold:
      break;
    case ArmMode::kServoJoints:
      drive_->CommandJointTargets(cmd.joint_targets);
      break;
    case ArmMode::kToolRotation:
      drive_->Command(cmd.tool_rotation);
      break;
  }
  if (cmd.gripper_write) rig_->CommandGripper(cmd.gripper_position, cmd.gripper_speed, cmd.gripper_force);
  return IoStatus::kOk;
}

}  // namespace slip

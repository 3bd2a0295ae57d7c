#include "engine/sim/sim_robot.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/config_error.h"

namespace slip {

SimRobot::SimRobot(const SimRobotConfig& config) : config_(config) {
  const double period = 1.0 / config_.tick_rate_hz;
  const double ratio = period / config_.rig.world.dt;
  steps_per_tick_ = static_cast<int>(std::llround(ratio));
  if (!(config_.tick_rate_hz > 0.0) || steps_per_tick_ < 1 || std::abs(ratio - steps_per_tick_) > 1e-9)
    throw ConfigError("control rate " + std::to_string(config_.tick_rate_hz) + " Hz: the physics step (" +
                      std::to_string(config_.rig.world.dt * 1e3) + " ms) must divide the control period exactly");
}

SimRobot::~SimRobot() = default;

RobotDescription SimRobot::Describe() const {
  RobotDescription d;
  d.tick_rate_hz = config_.tick_rate_hz;
  d.arm_control_rate_hz = config_.rig.control_rate_hz;
  d.tactile_rate_hz = config_.rig.tactile.frame_rate_hz;
  // joint limits and speed from the arm's URDF (known once connected; the UR5's before)
  for (int j = 0; j < kArmJoints; ++j) {
    const double limit = j == 2 ? M_PI : 2.0 * M_PI;
    d.joint_lower[j] = -limit;
    d.joint_upper[j] = limit;
  }
  if (rig_) {
    const RobotModel& arm = rig_->arm_model();
    const std::vector<int> movable = arm.MovableJoints();
    for (int j = 0; j < kArmJoints && j < static_cast<int>(movable.size()); ++j) {
      const JointModel& joint = arm.joints[movable[j]];
      d.joint_lower[j] = joint.lower;
      d.joint_upper[j] = joint.upper;
      if (joint.velocity_limit > 0.0) d.joint_speed_limit = std::min(d.joint_speed_limit, joint.velocity_limit);
    }
  }
  return d;
}

void SimRobot::Connect() {
  rig_ = std::make_unique<SlipRig>(config_.rig);
  // a person holds the object between the open fingers; the sensor's baseline is the mean of the
  // first frames (no contact force yet)
  rig_->HoldObject(true);
  std::array<double, kFrameTaxels> sum{};
  int frames = 0;
  const int steps = std::max(1, static_cast<int>(std::llround(config_.baseline_time / config_.rig.world.dt)));
  for (int i = 0; i < steps; ++i) {
    if (rig_->Step() == StepStatus::kFailed) break;
    if (!rig_->tactile().FrameReady()) continue;
    for (int k = 0; k < kFrameTaxels; ++k) sum[k] += rig_->tactile().frame().s[k];
    ++frames;
  }
  baseline_ = rig_->tactile().frame();
  for (int k = 0; k < kFrameTaxels && frames > 0; ++k)
    baseline_.s[k] = static_cast<uint16_t>(std::lround(sum[k] / frames));
  baseline_.d = {0, 0};
  t0_ = rig_->time();
  first_read_ = true;
  ended_ = IoStatus::kOk;
  reason_ = "";
  R_BT_start_ = rig_->kinematics().Forward(Eigen::Map<const JointVector>(rig_->arm_joints().data())).linear();
}

void SimRobot::Disconnect() noexcept { rig_.reset(); }

const char* SimRobot::failure_reason() const noexcept {
  if (reason_[0] == '\0' && ended_ == IoStatus::kFailed && rig_) return rig_->world().failure().c_str();
  return reason_;
}

double SimRobot::time() const { return rig_ ? rig_->time() - t0_ : 0.0; }

double SimRobot::ToolRotation(const Eigen::Matrix3d& R_BT) const {
  // rotation of the tool since the start about the grasp axis, from the actual TCP pose
  const Eigen::Matrix3d R_rel = R_BT_start_.transpose() * R_BT;  // in the start tool frame
  const Eigen::Vector3d axis = rig_->X_tool_pads().linear().col(0);
  const Eigen::AngleAxisd aa(R_rel);
  return aa.angle() * aa.axis().dot(axis);
}

void SimRobot::Fill(Observation& obs) const {
  obs.time = time();
  const std::vector<double>& q = rig_->arm_joints();
  const std::vector<double>& qd = rig_->arm_joint_velocities();
  for (int j = 0; j < kArmJoints; ++j) {
    obs.joint_positions[j] = q[j];
    obs.joint_velocities[j] = qd[j];
  }
  obs.X_BT = rig_->kinematics().Forward(Eigen::Map<const JointVector>(q.data()));
  obs.tool_rotation = ToolRotation(obs.X_BT.linear());
  obs.gripper = rig_->gripper_status();
  obs.tactile = rig_->tactile().frame();
  obs.tactile_fresh = fresh_;
  obs.tactile_baseline = baseline_;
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
  // advance the physics to the next tick; the person lets go once the gripper holds the object
  fresh_ = first_read_;
  const int steps = first_read_ ? 0 : steps_per_tick_;  // the first read returns the state at Connect
  first_read_ = false;
  for (int i = 0; i < steps; ++i) {
    if (rig_->Step() == StepStatus::kFailed) return ended_ = IoStatus::kFailed;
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
      rig_->CommandJointTargets(cmd.joint_targets);
      break;
    case ArmMode::kToolRotation:
      rig_->CommandToolRotation(cmd.tool_rotation);
      break;
  }
  if (cmd.gripper_write) rig_->CommandGripper(cmd.gripper_position, cmd.gripper_speed, cmd.gripper_force);
  return IoStatus::kOk;
}

}  // namespace slip

#include "tools/slipsim/sim_cell.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace slip::cli {

namespace {

// the robot read once per physics step: a cycle ends at whichever step the rig's UR cycle falls on
SimRobotConfig PerStep(SimRobotConfig config) {
  config.tick_rate_hz = 1.0 / config.rig.world.dt;
  return config;
}

}  // namespace

SimCell::SimCell(const SimRobotConfig& config) : robot_(PerStep(config)) {}

void SimCell::Connect() {
  robot_.Connect();
  summary_ = SimCellSummary{};
  have_request_ = false;
  ended_ = false;
  const IoStatus status = robot_.Read(obs_);
  fresh_ = obs_.tactile_fresh;
  target_ = obs_.joint_positions;
  angle0_ = robot_.rig().truth().angle;
  if (status != IoStatus::kOk) ended_ = true;
  if (status == IoStatus::kFailed) {
    summary_.failed = true;
    summary_.failure = robot_.failure_reason();
  }
  Record();
}

void SimCell::Record() {
  const double tool = obs_.tool_rotation;
  const double angle = robot_.rig().truth().angle - angle0_ + tool;
  summary_.duration = obs_.time;
  summary_.final_angle = angle;
  summary_.max_angle = std::max(summary_.max_angle, angle);
  summary_.final_tool_rotation = tool;
  summary_.gripper_position = obs_.gripper.g_po;
}

void SimCell::StopArm() {
  if (summary_.arm_stopped) return;
  summary_.arm_stopped = true;
  target_ = obs_.joint_positions;
  Command stop;
  stop.arm_mode = ArmMode::kServoJoints;
  stop.joint_targets = target_;
  (void)robot_.Write(stop);
}

bool SimCell::Tick(hw::UrMotion motion, const std::array<double, 6>& q, bool gripper_changed,
                   const hw::RobotiqGripperRequest& gripper) {
  if (ended_) return false;
  Command cmd;
  if (gripper_changed && gripper.r_act == 1 && gripper.r_gto == 1) {
    cmd.gripper_write = true;
    cmd.gripper_position = gripper.r_pr;
    cmd.gripper_speed = gripper.r_sp;
    cmd.gripper_force = gripper.r_fr;
    request_ = gripper;
    have_request_ = true;
    ++summary_.gripper_requests;
  }
  if (motion == hw::UrMotion::kStop) {
    ++summary_.stop_requests;
    StopArm();
  } else if (motion == hw::UrMotion::kServoJ && !summary_.arm_stopped) {
    cmd.arm_mode = ArmMode::kServoJoints;
    cmd.joint_targets = q;
    target_ = q;
    ++summary_.motion_requests;
  }
  IoStatus status = robot_.Write(cmd);
  // physics steps up to the next UR cycle (the step on which the rig's servo takes a target)
  fresh_ = false;
  while (status == IoStatus::kOk) {
    status = robot_.Read(obs_);
    fresh_ = fresh_ || obs_.tactile_fresh;
    if (robot_.rig().ArmCycleDue()) break;
  }
  ++summary_.ticks;
  if (status != IoStatus::kOk) {
    ended_ = true;
    if (status == IoStatus::kFailed) {
      summary_.failed = true;
      summary_.failure = robot_.failure_reason();
    }
  }
  Record();
  return !ended_;
}

hw::UrArmState SimCell::ArmState(std::int32_t program_state) const {
  hw::UrArmState s;
  s.timestamp = clock();
  s.actual_q = obs_.joint_positions;
  s.actual_qd = obs_.joint_velocities;
  s.target_q = target_;
  const Eigen::AngleAxisd aa(obs_.X_BT.linear());
  const Eigen::Vector3d r = aa.angle() * aa.axis();
  const Eigen::Vector3d p = obs_.X_BT.translation();
  s.actual_tcp_pose = {p.x(), p.y(), p.z(), r.x(), r.y(), r.z()};
  s.robot_mode = static_cast<std::int32_t>(hw::UrRobotMode::kRunning);
  s.safety_mode = static_cast<std::int32_t>(hw::UrSafetyMode::kNormal);
  s.runtime_state = program_state == static_cast<std::int32_t>(hw::UrProgramState::kRunning) ? 2 : 1;
  s.speed_scaling = 1.0;
  s.program_state = program_state;
  return s;
}

SimCellSummary SimCell::Summary() const {
  SimCellSummary s = summary_;
  s.gripper_closed = have_request_ && request_.r_pr == 255;
  return s;
}

std::string SimCellSummaryJson(const SimCellSummary& s) {
  constexpr double kDeg = 180.0 / M_PI;
  const nlohmann::json j{{"duration_s", s.duration},
                         {"ticks", s.ticks},
                         {"final_angle_deg", s.final_angle * kDeg},
                         {"max_angle_deg", s.max_angle * kDeg},
                         {"final_tool_rotation_deg", s.final_tool_rotation * kDeg},
                         {"motion_requests", s.motion_requests},
                         {"stop_requests", s.stop_requests},
                         {"gripper_requests", s.gripper_requests},
                         {"arm_stopped", s.arm_stopped},
                         {"gripper_closed", s.gripper_closed},
                         {"gripper_position", s.gripper_position},
                         {"failed", s.failed},
                         {"failure", s.failure}};
  return j.dump(2);
}

}  // namespace slip::cli

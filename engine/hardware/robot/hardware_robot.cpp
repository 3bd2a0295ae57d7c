#include "engine/hardware/robot/hardware_robot.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <thread>

#include "engine/core/grasp_frame.h"

namespace slip::hw {
namespace {

constexpr double kRateTolerance = 1e-6;  // [fraction] granted vs asked RTDE frequency

// tool0 in the arm base from RTDE's actual_TCP_pose (position [m], rotation vector [rad])
Eigen::Isometry3d PoseFromTcp(const std::array<double, 6>& p) noexcept {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  const Eigen::Vector3d r(p[3], p[4], p[5]);
  const double angle = r.norm();
  if (angle > 0.0) X.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  return X;
}

// the grasp frame with its x axis (the grasp axis) and origin kept, z = the base's up (z) in tool0
// at the start pose made perpendicular to x (as the simulator sets it up at its start pose)
Eigen::Isometry3d GraspFrameUprightAt(const Eigen::Isometry3d& X_TG, const Eigen::Isometry3d& X_BT) noexcept {
  const Eigen::Vector3d x = X_TG.linear().col(0).normalized();
  Eigen::Vector3d z = X_BT.linear().transpose() * Eigen::Vector3d::UnitZ();
  z -= z.dot(x) * x;
  if (z.norm() < 1e-9) return X_TG;  // the grasp axis points up: keep the gripper's own frame
  z.normalize();
  Eigen::Isometry3d out = X_TG;
  out.linear().col(0) = x;
  out.linear().col(1) = z.cross(x);
  out.linear().col(2) = z;
  return out;
}

bool SafetyModeAllowsMotion(std::int32_t mode) noexcept {
  return mode == static_cast<std::int32_t>(UrSafetyMode::kNormal) ||
         mode == static_cast<std::int32_t>(UrSafetyMode::kReduced);
}

}  // namespace

const char* UrSafetyModeName(std::int32_t safety_mode) noexcept {
  switch (static_cast<UrSafetyMode>(safety_mode)) {
    case UrSafetyMode::kNormal: return "NORMAL";
    case UrSafetyMode::kReduced: return "REDUCED";
    case UrSafetyMode::kProtectiveStop: return "PROTECTIVE_STOP";
    case UrSafetyMode::kRecovery: return "RECOVERY";
    case UrSafetyMode::kSafeguardStop: return "SAFEGUARD_STOP";
    case UrSafetyMode::kSystemEmergencyStop: return "SYSTEM_EMERGENCY_STOP";
    case UrSafetyMode::kRobotEmergencyStop: return "ROBOT_EMERGENCY_STOP";
    case UrSafetyMode::kViolation: return "VIOLATION";
    case UrSafetyMode::kFault: return "FAULT";
    case UrSafetyMode::kValidateJointId: return "VALIDATE_JOINT_ID";
    case UrSafetyMode::kUndefined: return "UNDEFINED_SAFETY_MODE";
    case UrSafetyMode::kAutomaticModeSafeguardStop: return "AUTOMATIC_MODE_SAFEGUARD_STOP";
    case UrSafetyMode::kSystemThreePositionEnablingStop: return "SYSTEM_THREE_POSITION_ENABLING_STOP";
  }
  return "UNKNOWN_SAFETY_MODE";
}

namespace {

// the servo steps once per RTDE cycle: its cycle is the arm's state package
RobotDescription ServoDescription(RobotDescription d, double rtde_hz) {
  d.arm_control_rate_hz = rtde_hz;
  return d;
}

// [s] a state package this close before a tick's time counts as the tick's (timestamps are sums of
// periods; packages are a millisecond or more apart)
constexpr double kTickTolerance = 1e-6;

}  // namespace

HardwareRobot::HardwareRobot(std::unique_ptr<ArmLink> arm, std::unique_ptr<GripperLink> gripper,
                             std::unique_ptr<TactileLink> tactile, const HardwareRobotConfig& config)
    : arm_(std::move(arm)),
      gripper_(std::move(gripper)),
      tactile_(std::move(tactile)),
      config_(config),
      servo_description_(ServoDescription(config.description, config.description.tick_rate_hz)),
      servo_(servo_description_, UrKinematics()),
      limits_(config.description, config.limits, config.description.tick_rate_hz),
      baseline_(config.baseline_frames < 1 ? 1 : config.baseline_frames),
      period_(1.0 / config.description.tick_rate_hz),
      tick_period_(1.0 / config.description.tick_rate_hz) {
  if (!arm_ || !gripper_ || !tactile_) throw HardwareError("HardwareRobot: the arm, gripper and tactile links are all needed");
  if (config_.baseline_frames < 1)
    throw HardwareError("HardwareRobot: tactile baseline of " + std::to_string(config_.baseline_frames) +
                        " frames: needs at least one");
  if (!(config_.stale_arm_cycles >= 1) || !(config_.stale_tactile_ticks >= 1))
    throw HardwareError("HardwareRobot: the stale limits must be at least one cycle");
  // a frame rate below the tick rate: the limit counts frame periods
  const RobotDescription& d = config_.description;
  const double ticks_per_frame = d.tactile_rate_hz > 0.0 ? d.tick_rate_hz / d.tactile_rate_hz : 1.0;
  stale_tactile_limit_ = config_.stale_tactile_ticks * std::max(1, static_cast<int>(std::ceil(ticks_per_frame - 1e-9)));
}

HardwareRobot::~HardwareRobot() { Disconnect(); }

void HardwareRobot::Connect() {
  Disconnect();
  ended_ = IoStatus::kOk;
  reason_[0] = '\0';
  stats_ = HardwareRobotStats{};
  have_request_ = false;
  program_seen_running_ = false;
  arm_->Connect();
  gripper_->Connect();
  tactile_->Connect();
  connected_ = true;
  const double tick_hz = config_.description.tick_rate_hz;
  const double rtde_hz = arm_->frequency_hz();
  if (!(rtde_hz >= tick_hz * (1.0 - kRateTolerance))) {
    const std::string granted = std::to_string(rtde_hz);
    Disconnect();
    throw HardwareError("RTDE: the controller grants " + granted + " Hz, below the bridge's tick of " +
                        std::to_string(tick_hz) + " Hz (each tick needs a state package): ask for more");
  }
  period_ = 1.0 / rtde_hz;
  // the baseline: fresh frames with the fingers open, while the arm holds (a lock-stepped server
  // advances once the client's inputs arrive)
  baseline_.Reset();
  bool have_status = false;
  const auto start = std::chrono::steady_clock::now();
  const double wait = config_.stale_arm_cycles * period_;
  // a hold before each state: each state then answers a request (a lock-stepped server advances on
  // requests)
  if (!arm_->SendMotion(UrMotion::kHold, state_.actual_q)) {
    const std::string why = arm_->failure_reason();
    Disconnect();
    throw HardwareError("arm: " + why);
  }
  while (!baseline_.ready()) {
    if (!arm_->WaitState(state_, wait)) {
      const std::string why = arm_->failure_reason();
      Disconnect();
      throw HardwareError("arm: no RTDE state while capturing the tactile baseline: " + why);
    }
    if (!gripper_->ReadStatus(gripper_status_)) {
      const std::string why = gripper_->failure_reason();
      Disconnect();
      throw HardwareError("gripper: " + why);
    }
    const bool touching = gripper_status_.g_obj == static_cast<std::uint8_t>(GripperObjectStatus::kStoppedOpening) ||
                          gripper_status_.g_obj == static_cast<std::uint8_t>(GripperObjectStatus::kStoppedClosing);
    if (!have_status && touching) {
      const int obj = gripper_status_.g_obj;
      Disconnect();
      throw HardwareError("gripper: the fingers touch something (gOBJ = " + std::to_string(obj) +
                          "): open them before connecting, the tactile baseline needs the pads free");
    }
    have_status = true;
    bool fresh = false;
    if (!PollTactile(fresh)) {
      const std::string why = tactile_->failure_reason();
      Disconnect();
      throw HardwareError("tactile: " + why);
    }
    if (fresh) baseline_.Add(frame_);
    if (baseline_.ready()) break;  // no request after the last state: the episode's first write is next
    if (!arm_->SendMotion(UrMotion::kHold, state_.actual_q)) {
      const std::string why = arm_->failure_reason();
      Disconnect();
      throw HardwareError("arm: " + why);
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > config_.baseline_timeout &&
        !baseline_.ready()) {
      const int got = baseline_.frames_added();
      Disconnect();
      throw HardwareError("tactile: " + std::to_string(got) + " of " + std::to_string(config_.baseline_frames) +
                          " baseline frames within " + std::to_string(config_.baseline_timeout) + " s");
    }
  }
  t0_ = state_.timestamp;
  const Eigen::Isometry3d X_BT = PoseFromTcp(state_.actual_tcp_pose);
  R_BT_start_ = X_BT.linear();
  // the grasp frame's z: the object's upright direction (against gravity, base z up) at this start pose
  config_.description.X_tool_grasp = GraspFrameUprightAt(config_.description.X_tool_grasp, X_BT);
  servo_description_ = ServoDescription(config_.description, rtde_hz);
  servo_ = ToolRotationServo(servo_description_, UrKinematics());
  limits_ = ClientLimits(config_.description, config_.limits, rtde_hz);
  servo_.Reset(X_BT, state_.actual_q);
  limits_.Reset(X_BT, state_.actual_q);
  fresh_ = true;
  stale_tactile_ = 0;
  first_read_ = true;
  tick_ = 0;
  arm_mode_ = ArmMode::kHold;
  joint_targets_ = state_.actual_q;
}

void HardwareRobot::Disconnect() noexcept {
  if (!connected_) return;
  tactile_->Disconnect();
  gripper_->Disconnect();
  arm_->Disconnect();
  connected_ = false;
}

IoStatus HardwareRobot::Fail(const char* format, ...) noexcept {
  va_list args;
  va_start(args, format);
  std::vsnprintf(reason_, sizeof(reason_), format, args);
  va_end(args);
  if (connected_) SafeStop();
  return ended_ = IoStatus::kFailed;
}

void HardwareRobot::SafeStop() noexcept {
  if (arm_->SendMotion(UrMotion::kStop, state_.actual_q)) stats_.arm_stopped = true;
  if (!config_.allow_motion) return;
  RobotiqGripperRequest close = have_request_ ? last_request_ : RobotiqGripperRequest{};
  if (!have_request_) {
    close.r_sp = config_.stop_close_speed;
    close.r_fr = config_.stop_close_force;
  }
  close.r_act = 1;
  close.r_gto = 1;
  close.r_pr = 255;
  if (gripper_->WriteRequest(close)) stats_.gripper_closed = true;
}

bool HardwareRobot::PollTactile(bool& fresh) noexcept {
  if (!tactile_->Latest(frame_, fresh)) return false;
  if (fresh || !(config_.tactile_grace > 0.0)) return true;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(config_.tactile_grace);
  while (!fresh && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::microseconds(100));
    if (!tactile_->Latest(frame_, fresh)) return false;
  }
  return true;
}

void HardwareRobot::Fill(Observation& obs) const noexcept {
  obs.time = static_cast<double>(tick_) * tick_period_;
  obs.joint_positions = state_.actual_q;
  obs.joint_velocities = state_.actual_qd;
  obs.X_BT = PoseFromTcp(state_.actual_tcp_pose);
  obs.tool_rotation = ToolRotationAboutGraspAxis(R_BT_start_, obs.X_BT.linear(), config_.description.X_tool_grasp);
  obs.gripper = gripper_status_;
  obs.tactile = frame_;
  obs.tactile_fresh = fresh_;
  obs.tactile_baseline = baseline_.baseline();
  obs.protective_stop = !SafetyModeAllowsMotion(state_.safety_mode);
  obs.oracle = OracleChannel{};
}

IoStatus HardwareRobot::CheckArmState() noexcept {
  const double t = state_.timestamp - t0_;
  if (!SafetyModeAllowsMotion(state_.safety_mode))
    return Fail("the arm stopped itself: safety mode %s (%d) at t = %.3f s", UrSafetyModeName(state_.safety_mode),
                state_.safety_mode, t);
  if (state_.program_state == static_cast<std::int32_t>(UrProgramState::kWatchdogStop))
    return Fail("the control program's watchdog stopped the arm at t = %.3f s (its inputs stopped changing)", t);
  if (state_.program_state == static_cast<std::int32_t>(UrProgramState::kRunning)) program_seen_running_ = true;
  if (program_seen_running_ && state_.program_state == static_cast<std::int32_t>(UrProgramState::kNotRunning))
    return Fail("the control program stopped at t = %.3f s", t);
  return IoStatus::kOk;
}

IoStatus HardwareRobot::Read(Observation& obs) noexcept {
  if (!connected_) {
    std::snprintf(reason_, sizeof(reason_), "HardwareRobot: not connected");
    return IoStatus::kFailed;
  }
  if (ended_ != IoStatus::kOk) return ended_;
  if (!first_read_) {
    // the state packages up to the next tick's, each earlier one a UR cycle of the latest command;
    // then the gripper's registers and the latest tactile frame
    ++tick_;
    const double due = static_cast<double>(tick_) * tick_period_;
    const double wait = config_.stale_arm_cycles * period_;
    bool fresh = false;
    for (;;) {
      if (!arm_->WaitState(state_, wait))
        return Fail("arm after t = %.3f s (waiting at most %d cycles, %.0f ms, for the next state): %s",
                    state_.timestamp - t0_, config_.stale_arm_cycles, wait * 1e3, arm_->failure_reason());
      if (CheckArmState() != IoStatus::kOk) {
        Fill(obs);  // the state that stopped (protective_stop set)
        return ended_;
      }
      limits_.Measure(state_.actual_qd);
      bool arrived = false;
      if (!tactile_->Latest(frame_, arrived))
        return Fail("tactile at t = %.3f s: %s", state_.timestamp - t0_, tactile_->failure_reason());
      fresh = fresh || arrived;
      if (state_.timestamp - t0_ + kTickTolerance >= due) break;
      if (!ArmCycle()) return Fail("arm at t = %.3f s: %s", state_.timestamp - t0_, arm_->failure_reason());
    }
    if (!gripper_->ReadStatus(gripper_status_))
      return Fail("gripper at t = %.3f s: %s", state_.timestamp - t0_, gripper_->failure_reason());
    if (!fresh && !PollTactile(fresh))
      return Fail("tactile at t = %.3f s: %s", state_.timestamp - t0_, tactile_->failure_reason());
    fresh_ = fresh;
    stale_tactile_ = fresh ? 0 : stale_tactile_ + 1;
  } else {
    limits_.Measure(state_.actual_qd);
    if (CheckArmState() != IoStatus::kOk) {
      Fill(obs);
      return ended_;
    }
  }
  first_read_ = false;
  ++stats_.ticks;
  Fill(obs);
  if (stale_tactile_ >= stale_tactile_limit_)
    return Fail("tactile: no fresh frame in %d ticks at t = %.3f s", stale_tactile_, obs.time);
  if (obs.time + 1e-9 >= config_.duration) ended_ = IoStatus::kFinished;
  return ended_;
}

bool HardwareRobot::SendServo(JointTargets target) noexcept {
  if (!limits_.Apply(target, state_.timestamp - t0_)) return arm_->SendMotion(UrMotion::kHold, state_.actual_q);
  return arm_->SendMotion(UrMotion::kServoJ, target);
}

IoStatus HardwareRobot::Write(const Command& cmd) noexcept {
  if (!connected_) {
    std::snprintf(reason_, sizeof(reason_), "HardwareRobot: not connected");
    return IoStatus::kFailed;
  }
  if (ended_ != IoStatus::kOk) return ended_;
  // the gripper first: its request is in the register bank before the cycle the arm request ends
  if (cmd.gripper_write) {
    RobotiqGripperRequest request;
    request.r_pr = cmd.gripper_position;
    request.r_sp = cmd.gripper_speed;
    request.r_fr = cmd.gripper_force;
    if (config_.allow_motion) {
      if (!gripper_->WriteRequest(request))
        return Fail("gripper at t = %.3f s: %s", state_.timestamp - t0_, gripper_->failure_reason());
      ++stats_.gripper_writes_sent;
      last_request_ = request;
      have_request_ = true;
    } else {
      ++stats_.gripper_writes_withheld;
    }
  }
  // then the arm: the command answers the tick's state package, last (a lock-stepped server
  // advances once it arrives); it stays the latest for the UR cycles until the next tick
  arm_mode_ = cmd.arm_mode;
  switch (cmd.arm_mode) {
    case ArmMode::kServoJoints:
      servo_.Deactivate();
      joint_targets_ = cmd.joint_targets;
      break;
    case ArmMode::kToolRotation:
      servo_.SetTarget(cmd.tool_rotation);
      break;
    case ArmMode::kHold:
      break;
  }
  if (!ArmCycle()) return Fail("arm at t = %.3f s: %s", state_.timestamp - t0_, arm_->failure_reason());
  return IoStatus::kOk;
}

bool HardwareRobot::ArmCycle() noexcept {
  ++stats_.arm_cycles;
  if (arm_mode_ == ArmMode::kServoJoints) return SendServo(joint_targets_);
  // kToolRotation, and kHold while the servo still turns toward its latest target (as in the simulator)
  JointTargets target{};
  if (servo_.Update(state_.actual_q, target)) return SendServo(target);
  return arm_->SendMotion(UrMotion::kHold, state_.actual_q);
}

}  // namespace slip::hw

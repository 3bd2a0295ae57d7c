#include "tests/hardware/robot/fake_links.h"

#include <Eigen/Geometry>

#include "engine/core/ur_kinematics.h"

namespace slip::testing_support {

void FakeArmLink::Connect() {
  if (connected_) throw hw::HardwareError("fake arm: connected twice");
  connected_ = true;
  states_ = 0;
  q_ = target_ = kFakeStartJoints;
  reason_ = "";
}

bool FakeArmLink::WaitState(hw::UrArmState& out, double timeout_s) noexcept {
  last_timeout_ = timeout_s;
  if (!connected_) {
    reason_ = "fake arm: not connected";
    return false;
  }
  if (states_ == script_.broken_at_state) {
    reason_ = "fake arm: connection reset by peer";
    return false;
  }
  if (script_.states_before_silence >= 0 && states_ >= script_.states_before_silence) {
    reason_ = "fake arm: timed out";
    return false;
  }
  if (last_motion_ == hw::UrMotion::kServoJ) q_ = target_;
  out.timestamp = 100.0 + states_ / script_.frequency_hz;
  out.actual_q = q_;
  out.target_q = target_;
  out.actual_qd.fill(0.0);
  const Eigen::Isometry3d X = UrKinematics().Forward(Eigen::Map<const JointVector>(q_.data()));
  const Eigen::AngleAxisd aa(X.linear());
  const Eigen::Vector3d r = aa.angle() * aa.axis();
  out.actual_tcp_pose = {X.translation().x(), X.translation().y(), X.translation().z(), r.x(), r.y(), r.z()};
  out.robot_mode = static_cast<std::int32_t>(hw::UrRobotMode::kRunning);
  out.safety_mode = script_.safety_mode_at_state >= 0 && states_ >= script_.safety_mode_at_state
                        ? script_.safety_mode
                        : static_cast<std::int32_t>(hw::UrSafetyMode::kNormal);
  out.runtime_state = 2;
  out.speed_scaling = 1.0;
  out.program_state = script_.watchdog_at_state >= 0 && states_ >= script_.watchdog_at_state
                          ? static_cast<std::int32_t>(hw::UrProgramState::kWatchdogStop)
                          : static_cast<std::int32_t>(hw::UrProgramState::kRunning);
  ++states_;
  return true;
}

bool FakeArmLink::SendMotion(hw::UrMotion motion, const std::array<double, 6>& q) noexcept {
  if (!connected_) {
    reason_ = "fake arm: not connected";
    return false;
  }
  last_motion_ = motion;
  if (motion == hw::UrMotion::kServoJ) {
    target_ = q;
    ++motion_;
  }
  if (motion == hw::UrMotion::kStop) ++stops_;
  return true;
}

void FakeGripperLink::Connect() {
  reads_ = 0;
  writes_ = 0;
  reason_ = "";
  status = RobotiqGripperStatus{};
}

bool FakeGripperLink::WriteRequest(const hw::RobotiqGripperRequest& request) noexcept {
  last_ = request;
  ++writes_;
  status.g_gto = request.r_gto;
  status.g_pr = request.r_pr;
  return true;
}

bool FakeGripperLink::ReadStatus(RobotiqGripperStatus& out) noexcept {
  if (reads_++ == fail_at_read_) {
    reason_ = "fake gripper: serial port gone";
    return false;
  }
  out = status;
  return true;
}

bool FakeTactileLink::Latest(TactileFrame& frame, bool& fresh) noexcept {
  fresh = stall_at_ < 0 || calls_ < stall_at_;
  if (fresh) {
    frame.s.fill(1000);
    frame.d.fill(0);
    frame.time = calls_ * 0.01;
  }
  ++calls_;
  return true;
}

}  // namespace slip::testing_support

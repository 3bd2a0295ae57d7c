#pragma once
// In-memory device links for HardwareRobot's tests: a kinematic UR arm (servoj targets reached in
// the next cycle, the TCP pose from the UR5 kinematics), a 2F-85 register bank and a tactile stream,
// each with a scripted fault. No allocation after Connect, so the RobotInterface contract holds.

#include <array>
#include <cstdint>

#include "engine/hardware/hardware_links.h"

namespace slip::testing_support {

/// A UR5 start pose away from singularities [rad].
constexpr std::array<double, 6> kFakeStartJoints{0.0, -1.2, 1.4, -1.77, -1.5708, 0.3};

struct FakeArmScript {
  double frequency_hz = 100.0;     ///< [Hz] granted
  int states_before_silence = -1;  ///< WaitState times out from this state on (-1 = never)
  int broken_at_state = -1;        ///< the link breaks at this state
  int safety_mode_at_state = -1;   ///< the safety mode becomes `safety_mode` from this state on
  std::int32_t safety_mode = 3;
  int watchdog_at_state = -1;      ///< program_state reports the watchdog stop from this state on
};

class FakeArmLink final : public hw::ArmLink {
 public:
  explicit FakeArmLink(const FakeArmScript& script = {}) : script_(script) {}
  void Connect() override;
  void Disconnect() noexcept override { connected_ = false; }
  double frequency_hz() const noexcept override { return script_.frequency_hz; }
  bool WaitState(hw::UrArmState& out, double timeout_s) noexcept override;
  bool SendMotion(hw::UrMotion motion, const std::array<double, 6>& q) noexcept override;
  std::uint64_t motion_commands_sent() const noexcept override { return motion_; }
  const char* failure_reason() const noexcept override { return reason_; }

  int states() const { return states_; }
  hw::UrMotion last_motion() const { return last_motion_; }
  const std::array<double, 6>& q() const { return q_; }
  std::uint64_t stops() const { return stops_; }
  double last_timeout() const { return last_timeout_; }

 private:
  FakeArmScript script_;
  bool connected_ = false;
  int states_ = 0;
  std::array<double, 6> q_ = kFakeStartJoints, target_ = kFakeStartJoints;
  hw::UrMotion last_motion_ = hw::UrMotion::kHold;
  std::uint64_t motion_ = 0, stops_ = 0;
  double last_timeout_ = 0.0;
  const char* reason_ = "";
};

class FakeGripperLink final : public hw::GripperLink {
 public:
  explicit FakeGripperLink(int fail_at_read = -1) : fail_at_read_(fail_at_read) {}
  void Connect() override;
  void Disconnect() noexcept override {}
  bool WriteRequest(const hw::RobotiqGripperRequest& request) noexcept override;
  bool ReadStatus(RobotiqGripperStatus& out) noexcept override;
  const char* failure_reason() const noexcept override { return reason_; }

  int writes() const { return writes_; }
  const hw::RobotiqGripperRequest& last_request() const { return last_; }
  RobotiqGripperStatus status;  ///< what ReadStatus reports (gPR follows the requests)

 private:
  int fail_at_read_;
  int reads_ = 0, writes_ = 0;
  hw::RobotiqGripperRequest last_;
  const char* reason_ = "";
};

class FakeTactileLink final : public hw::TactileLink {
 public:
  /// A fresh frame (1000 counts) on every call until call `stall_at` (-1 = never).
  explicit FakeTactileLink(int stall_at = -1) : stall_at_(stall_at) {}
  void Connect() override { calls_ = 0; }
  void Disconnect() noexcept override {}
  bool Latest(TactileFrame& frame, bool& fresh) noexcept override;
  const char* failure_reason() const noexcept override { return ""; }

 private:
  int stall_at_;
  int calls_ = 0;
};

}  // namespace slip::testing_support

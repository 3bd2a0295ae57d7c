#include "engine/core/fault_injecting_robot.h"

namespace slip {

void FaultInjectingRobot::Connect() {
  robot_.Connect();
  ended_ = IoStatus::kOk;
  have_last_ = false;
  stale_reads_ = dropped_reads_ = 0;
  stopped_ = gripper_faulted_ = false;
}

IoStatus FaultInjectingRobot::Read(Observation& obs) noexcept {
  if (ended_ != IoStatus::kOk) return robot_.Read(obs);  // sticky: the wrapped robot answers
  Observation now;
  const IoStatus status = robot_.Read(now);
  if (status != IoStatus::kOk) ended_ = status;
  if (status == IoStatus::kFailed) return status;
  const double t = now.time;
  stopped_ = stopped_ || Due(plan_.protective_stop_at, t);
  gripper_faulted_ = gripper_faulted_ || Due(plan_.gripper_fault_at, t);
  if (have_last_ && Due(plan_.stale_state_at, t) && stale_reads_ < plan_.stale_state_reads) {
    // the state stops updating: the last observation again, without a fresh frame
    ++stale_reads_;
    obs = last_;
    obs.tactile_fresh = false;
  } else {
    if (have_last_ && Due(plan_.drop_tactile_at, t) && dropped_reads_ < plan_.drop_tactile_reads) {
      ++dropped_reads_;
      now.tactile = held_frame_;
      now.tactile_fresh = false;
    } else {
      held_frame_ = now.tactile;
    }
    last_ = now;
    have_last_ = true;
    obs = now;
  }
  if (stopped_) obs.protective_stop = true;
  if (gripper_faulted_) obs.gripper.g_flt = plan_.gripper_fault;
  return status;
}

IoStatus FaultInjectingRobot::Write(const Command& cmd) noexcept {
  // a stopped arm does not move and a faulted gripper takes no request
  Command out = cmd;
  if (stopped_) out.arm_mode = ArmMode::kHold;
  if (gripper_faulted_) out.gripper_write = false;
  return robot_.Write(out);
}

}  // namespace slip

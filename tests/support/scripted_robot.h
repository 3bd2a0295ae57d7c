#pragma once
// A RobotInterface for tests: plays back a list of Observations, one per Read, and records every
// Command written. Keeps the RobotInterface contract (tests/support/robot_contract.h), so the control
// loop, recorders and controllers can be tested against it without a simulator.

#include <cstddef>
#include <functional>
#include <vector>

#include "engine/core/robot_interface.h"

namespace slip::testing_support {

/// A UR5-like description: 100 Hz ticks, +-2 pi joint limits (elbow +-pi), 180 deg/s.
RobotDescription ScriptedRobotDescription(double tick_rate_hz = 100.0);

/// `ticks` observations at `tick_rate_hz`: time i / rate, a fresh tactile frame (counts 1000, frame
/// time = the tick's time) every tick, the gripper activated and idle; `edit(i, obs)` (optional)
/// changes observation i (joint states, tactile frames, gripper status, faults).
std::vector<Observation> MakeScript(int ticks, double tick_rate_hz = 100.0,
                                    const std::function<void(int, Observation&)>& edit = {});

class ScriptedRobot final : public RobotInterface {
 public:
  /// Read i (0 = the first after Connect) returns script[i]; the last one returns kFinished.
  explicit ScriptedRobot(std::vector<Observation> script,
                         RobotDescription description = ScriptedRobotDescription());

  RobotDescription Describe() const override { return description_; }
  /// Rewinds the script and clears the recorded commands (their capacity is kept).
  void Connect() override;
  void Disconnect() noexcept override { connected_ = false; }
  IoStatus Read(Observation& obs) noexcept override;
  IoStatus Write(const Command& cmd) noexcept override;
  const char* failure_reason() const noexcept override { return reason_; }
  bool real_time() const noexcept override { return real_time_; }

  /// Read number `read` (0-based) returns kFailed with `reason` (a string literal) instead of its
  /// observation.
  void FailAtRead(int read, const char* reason);
  /// Called at the start of every Read with its number (e.g. to advance a test's clock).
  void OnRead(std::function<void(int)> hook) { on_read_ = std::move(hook); }
  void SetRealTime(bool real_time) { real_time_ = real_time; }

  const std::vector<Command>& commands() const { return commands_; }
  int reads() const { return next_; }

 private:
  IoStatus Stop(IoStatus status, const char* reason) noexcept;

  std::vector<Observation> script_;
  RobotDescription description_;
  std::vector<Command> commands_;      // capacity reserved at Connect: Write never allocates
  std::function<void(int)> on_read_;
  int next_ = 0;                       // the next Read's index into the script
  int fail_read_ = -1;
  const char* fail_reason_ = "";
  const char* reason_ = "";
  IoStatus sticky_ = IoStatus::kOk;    // kFinished or kFailed once reached
  bool connected_ = false;
  bool real_time_ = false;
};

}  // namespace slip::testing_support

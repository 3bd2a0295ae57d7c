#pragma once
// The per-tick record of an episode on the real robot (`slipsim bridge --csv`): the columns of
// `slipsim run --csv` that a robot without ground truth can fill (the angles and pad forces stay
// empty), then what the bridge sent or, in a dry run, would have sent: the arm command and the
// gripper request. Rows are kept in memory (reserved up front) and written at the end.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/scenario/episode.h"

namespace slip::cli {

struct BridgeSample {
  double time = 0.0;                // [s] robot clock
  double tool_rotation = 0.0;       // [rad] from the TCP pose
  double estimate = 0.0;            // [rad] the controller's (NaN if none)
  double prediction_last = 0.0;     // [rad] its prediction at the last horizon step (NaN if none)
  std::uint8_t gripper_position = 0;  // gPO
  ControllerPhase phase = ControllerPhase::kNone;
  ArmMode arm_mode = ArmMode::kHold;  // the command of the tick (after the safety filter)
  double command_tool_rotation = 0.0;  // [rad] for kToolRotation
  bool gripper_write = false;
  std::uint8_t gripper_request = 0;   // rPR when gripper_write
};

class BridgeRecorder final : public EpisodeObserver {
 public:
  /// Room for `ticks` rows without reallocating; `log_commands`: one stderr line per change of
  /// the arm command and per gripper request ("would send" in a dry run).
  BridgeRecorder(std::size_t ticks, bool log_commands, bool dry_run);
  /// Binds the episode whose loop's last command is read (call before Start).
  void Watch(const Episode& episode) { episode_ = &episode; }
  void Observe(const Observation& obs, const Controller& controller) override;
  const std::vector<BridgeSample>& samples() const { return samples_; }
  /// Writes the rows; throws ConfigError when the file cannot be written.
  void WriteCsv(const std::string& file) const;

 private:
  const Episode* episode_ = nullptr;
  std::vector<BridgeSample> samples_;
  bool log_ = false;
  bool dry_run_ = true;
  ArmMode logged_mode_ = ArmMode::kHold;
};

}  // namespace slip::cli

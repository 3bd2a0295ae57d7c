#pragma once
// The calibration of the bundled objects as data: each object's grid-searched opening (with its
// slip times) and the dpm_stopper's lookahead chosen by a sweep on the training objects, each with
// where it came from. The repository ships assets/calibration/calibration.yaml (format in
// assets/README.md); `tools/run reproduce` writes a fresh one from its grid search and sweep.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slip {

/// One object's grid search: the smallest opening in 0..15 units after a full grasp at which it
/// slips past 90 deg within 7 s.
struct CalibratedOpening {
  int open_units = 0;        ///< [units] of the 2F-85 position register, opened from the full grasp
  double time_to_90 = -1.0;  ///< [s] from the slope, at that opening; -1 = not within 7 s
  double time_to_180 = -1.0; ///< [s] from the slope; -1 = not within 7 s
};

/// Where a calibrated value came from.
struct CalibrationProvenance {
  std::string source;        ///< the command that measured it
  std::uint64_t seed = 0;    ///< its seed
  std::string commit;        ///< git commit of the tree that measured it
  std::string date;          ///< when (ISO 8601, UTC)
};

struct Calibration {
  std::string file;                                   ///< where it was read from
  std::map<std::string, CalibratedOpening> openings;  ///< by object id
  double openings_step = 1e-3;                        ///< [s] the physics step the grid search ran at
  CalibrationProvenance openings_provenance;
  int lookahead = 0;                                  ///< the dpm_stopper's l [prediction steps of 10 ms], 0..19
  std::vector<std::string> lookahead_objects;         ///< the objects the sweep chose it on
  int lookahead_trials = 0;                           ///< seeded trials per object and l in that sweep (0 = not recorded)
  CalibrationProvenance lookahead_provenance;

  /// The opening [units] of an object id, nullopt for an id the file does not list.
  std::optional<int> OpeningUnits(const std::string& object_id) const;
};

/// Reads a calibration file. A missing or malformed file, an unknown key or a value out of range
/// throws ConfigError (`file[:line]: key 'name': problem: hint`, one line).
Calibration LoadCalibration(const std::string& file);

/// The calibration file this process uses: $SLIPSIM_CALIBRATION when set (tools/run reproduce sets
/// it to the one it wrote), else the shipped assets/calibration/calibration.yaml of this build's tree.
std::string CalibrationFile();

/// LoadCalibration(CalibrationFile()), read on first use and kept (thread-safe). Commands that need
/// no opening or lookahead never read it.
const Calibration& ActiveCalibration();

/// Why a scene stepping at `dt` [s] cannot take the active calibration's openings, or nullopt when it
/// can: the openings hold for the physics step they were grid-searched at (`openings_step`). The grid
/// search finds the firmest grip that slips, which sits where a grip either creeps on or comes to rest
/// after the slope, and at another step that edge can move by a unit (engine/README.md, "Convergence in
/// the step and the solver"). Reads the active calibration: ask only where an opening would come from it.
std::optional<std::string> CalibratedStepMismatch(double dt);

}  // namespace slip

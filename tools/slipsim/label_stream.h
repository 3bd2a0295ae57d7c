#pragma once
// Labels for demonstrations on the real robot: a recorded angle stream (the paper's accelerometer,
// or any angle sensor on the object) as a CSV of `t_s,angle_deg` rows in the robot's episode clock
// (seconds since the bridge connected, as `slipsim bridge --csv` writes t_s), one file per
// demonstration. Read interpolates linearly at the observation's time (held at the ends).

#include <string>
#include <vector>

#include "engine/dpm/dpm_collect.h"

namespace slip::cli {

class CsvLabelStream final : public DpmLabelSource {
 public:
  /// Reads the file; throws ConfigError "FILE:LINE: problem" for a missing file, a malformed or
  /// non-finite row, times that do not increase, or no rows.
  explicit CsvLabelStream(const std::string& file);
  DpmLabel Read(const Observation& obs) override;

  const std::vector<double>& times() const { return t_; }     ///< [s]
  const std::vector<double>& angles() const { return angle_; }  ///< [rad]

 private:
  std::vector<double> t_, angle_;
  std::size_t next_ = 0;  // the interval Read found last (reads go forward in time)
};

/// `pattern` with "%d" replaced by the demonstration index (unchanged without one).
std::string LabelFileForDemo(const std::string& pattern, int index);

}  // namespace slip::cli

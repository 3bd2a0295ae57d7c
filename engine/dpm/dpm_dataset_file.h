#pragma once
// The demonstrations file (HDF5, layout in README "Datasets and the DPM"):
//   /            attrs format = "slipsim-dpm-dataset", format_version, frame_rate_hz, collect_seed,
//                      objects (comma-separated), demos, generator
//   /demos/NNNN  one group per demonstration, in collect order:
//                datasets static_frames uint16 [N,56], dynamic_frames int16 [N,2], label_angle f64 [N] [rad],
//                true_angle f64 [N] [rad], time f64 [N] [s], baseline uint16 [56];
//                attrs object, opening_units, seed, grasp_offset_m, object_tilt_rad, friction_scale,
//                baseline_spread_counts, time_to_180_s, and in a randomized collect randomized_<name> (f64)
// A block of a sharded collect (OUT.blocks/demos_NNNNN.h5) is the same format with a root attribute
// `block` (JSON: stage, block, first, count, skipped, fingerprint).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/dpm/dpm_demonstration.h"

namespace slip {

constexpr int kDpmDatasetFormatVersion = 1;

struct DpmDataset {
  double frame_rate_hz = 100.0;        // [Hz]
  uint64_t collect_seed = 0;
  std::vector<DpmDemonstration> demos;
};

struct DpmDatasetHeader {
  double frame_rate_hz = 100.0;        // [Hz]
  uint64_t collect_seed = 0;
};

/// Writes a dataset file demonstration by demonstration (memory bounded by one demonstration); the
/// root attributes go in at Finish. The same demonstrations give the same bytes (no timestamps).
/// Throws ConfigError("<path>: ...") when the file cannot be written.
class DpmDatasetWriter {
 public:
  DpmDatasetWriter(const std::string& path, const DpmDatasetHeader& header);
  ~DpmDatasetWriter();
  DpmDatasetWriter(const DpmDatasetWriter&) = delete;
  DpmDatasetWriter& operator=(const DpmDatasetWriter&) = delete;
  /// The next demonstration, as demos/NNNN in the order appended.
  void Append(const DpmDemonstration& demo);
  /// An extra string attribute of the root (e.g. a block's description), written at Finish.
  void SetAttribute(const std::string& name, const std::string& value);
  int64_t demos() const;
  /// Writes the root attributes and closes the file.
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes (replacing) `path`. Throws ConfigError("<path>: ...") when it cannot be written.
void WriteDpmDataset(const std::string& path, const DpmDataset& dataset);

/// Reads `path`; throws ConfigError("<path>: ...") for a missing or corrupt file, a wrong format or
/// version, or a demonstration whose datasets disagree in length.
DpmDataset ReadDpmDataset(const std::string& path);

/// A string attribute of the file's root ("" when absent); ConfigError for a file that is no HDF5.
std::string ReadDpmDatasetAttribute(const std::string& path, const std::string& name);

}  // namespace slip

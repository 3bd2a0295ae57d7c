#pragma once
// A demonstrations dataset seen through its index: per demo the object and the label angles (what the
// example selection needs: windows, balancing, split), and the frames of one demo at a time on demand.
// A file (DpmDatasetReader) and a dataset in memory (DpmInMemorySource) both serve training this way, so
// a large file trains without being loaded whole (README "Datasets and the DPM", Streaming).

#include <cstdint>
#include <string>
#include <vector>

#include "engine/dpm/dpm_dataset_file.h"

namespace slip {

struct DpmDemoIndex {
  std::string object;                  // object id or URDF path
  std::vector<double> label_angle;     // per frame [rad] (the training target)

  int frames() const { return static_cast<int>(label_angle.size()); }
};

struct DpmDatasetIndex {
  double frame_rate_hz = 100.0;        // [Hz]
  uint64_t collect_seed = 0;
  std::vector<DpmDemoIndex> demos;     // in the dataset's order
};

/// The index of a dataset in memory (copies the objects and labels).
DpmDatasetIndex DpmIndexOf(const DpmDataset& dataset);

/// The index of a dataset and its demonstrations one at a time.
class DpmDemoSource {
 public:
  virtual ~DpmDemoSource() = default;
  virtual const DpmDatasetIndex& index() const = 0;
  /// Demo `k` (0 <= k < index().demos.size()) whole; the reference stays valid until the next call.
  /// Throws ConfigError naming the file when it cannot be read.
  virtual const DpmDemonstration& Demo(int k) = 0;
};

/// A dataset already in memory (analysis, tests); it must outlive the source.
class DpmInMemorySource : public DpmDemoSource {
 public:
  explicit DpmInMemorySource(const DpmDataset& dataset) : dataset_(dataset), index_(DpmIndexOf(dataset)) {}
  const DpmDatasetIndex& index() const override { return index_; }
  const DpmDemonstration& Demo(int k) override { return dataset_.demos[static_cast<size_t>(k)]; }

 private:
  const DpmDataset& dataset_;
  DpmDatasetIndex index_;
};

}  // namespace slip

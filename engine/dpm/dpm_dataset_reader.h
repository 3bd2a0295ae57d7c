#pragma once
// Reads a demonstrations file (layout in dpm_dataset_file.h) without loading it whole: the constructor
// opens the file once, checks its format and every demo's dataset shapes, and keeps the index (objects,
// label angles); Demo(k) reads one demo's frames when asked. Memory: the index (8 bytes per frame) and one
// demo, whatever the file's size.

#include <memory>
#include <string>

#include "engine/dpm/dpm_dataset_index.h"

namespace slip {

class DpmDatasetReader : public DpmDemoSource {
 public:
  /// Throws ConfigError("<path>: ...") for a missing, corrupt or truncated file, a wrong format or version,
  /// a missing demo group or attribute, or a demonstration whose datasets disagree in length.
  explicit DpmDatasetReader(const std::string& path);
  ~DpmDatasetReader() override;
  DpmDatasetReader(const DpmDatasetReader&) = delete;
  DpmDatasetReader& operator=(const DpmDatasetReader&) = delete;

  const std::string& path() const { return path_; }
  const DpmDatasetIndex& index() const override { return index_; }
  /// Reads demo `k` (attributes and randomized draws, frames, labels, baseline); throws ConfigError("<path>: demos/NNNN: ...").
  const DpmDemonstration& Demo(int k) override;
  /// Every demo, in order (the whole file in memory; ReadDpmDataset is this).
  DpmDataset ReadAll();

 private:
  struct File;
  std::string path_;
  std::unique_ptr<File> file_;
  DpmDatasetIndex index_;
  DpmDemonstration demo_;   // the latest Demo(), its buffers reused
};

}  // namespace slip

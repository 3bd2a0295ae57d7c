#pragma once
// Where a sharded run keeps its blocks: a folder (by default next to the output, OUT.blocks) with a
// manifest (manifest.json: the run's fingerprint and, per stage, its plan and block files) and one file
// per finished block (STAGE_NNNNN.EXT). A block is written under a temporary name and renamed when
// whole, so a killed process leaves whole blocks or none; `--resume` reuses the whole ones.
//
// The fingerprint is everything that decides the output's bytes (command, seed, objects, ranges,
// program version): every block carries it, and a block or manifest of another run is an error naming
// the file and the first setting that differs.

#include <nlohmann/json.hpp>

#include <string>

#include "engine/scale/block_plan.h"
#include "engine/scale/process_group.h"

namespace slip::scale {

enum class BlockMode {
  kFresh,     // a new run: the folder must hold no blocks of an earlier run
  kResume,    // reuse the folder's whole blocks (they must be this run's), compute the rest
  kSelected,  // a job-array task: compute the selected blocks that are missing, merge nothing
  kMergeOnly, // compute nothing: every block must be there
};

class BlockDirectory {
 public:
  /// Opens (rank 0 creates) `dir` for the run `fingerprint` (a JSON object). Throws ConfigError for a
  /// manifest of another run, or (kFresh) blocks left by an earlier one.
  BlockDirectory(ProcessGroup& group, std::string dir, nlohmann::json fingerprint, BlockMode mode);

  const std::string& dir() const { return dir_; }
  const nlohmann::json& fingerprint() const { return fingerprint_; }
  BlockMode mode() const { return mode_; }

  /// Records a stage's plan in the manifest (rank 0 writes it).
  void DescribeStage(const std::string& stage, const BlockPlan& plan, const std::string& extension);
  /// The block's file, and a temporary name beside it unique to this process and thread.
  std::string BlockPath(const std::string& stage, int block, const std::string& extension) const;
  std::string TempPath(const std::string& final_path) const;
  /// Renames the finished temporary file to its block name (atomic on one file system).
  void Commit(const std::string& temp_path, const std::string& final_path) const;
  static bool Exists(const std::string& path);

  /// Throws ConfigError("<file>: a block of another run: <key>: <there> there, <here> here") unless
  /// `found` equals this run's fingerprint.
  void CheckFingerprint(const std::string& file, const nlohmann::json& found) const;

  /// Removes the folder (rank 0), after the merged output is in place.
  void Remove() const;

 private:
  void WriteManifest() const;

  ProcessGroup& group_;
  std::string dir_;
  nlohmann::json fingerprint_;
  BlockMode mode_;
  nlohmann::json stages_ = nlohmann::json::object();
};

/// The first difference between two fingerprints as "key: A there, B here" ("" when equal).
std::string FingerprintDifference(const nlohmann::json& there, const nlohmann::json& here);

}  // namespace slip::scale

#pragma once
// Collecting in simulation, spread over processes (MPI) and threads, in blocks (engine/scale):
//   stage "openings": the grid search of each object without a given opening, one object an item;
//   stage "demos":    demonstration i (its seed from (seed, i)), `block_size` a block, each block an
//                     HDF5 dataset file (OUT.blocks/demos_NNNNN.h5) with a root attribute `block`
//                     (JSON: stage, block, first, count, skipped, fingerprint);
//   merge:            rank 0 copies the blocks in index order into OUT (written under a temporary
//                     name, renamed when whole), then removes the block folder.
// The file does not depend on the number of processes or threads, nor on resuming.

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/dpm/dpm_collect.h"
#include "engine/scale/sharded_run.h"

namespace slip {

constexpr int kDpmDemosPerBlock = 16;

struct DpmShardedCollectResult {
  std::map<std::string, int> openings;  // per object [units]
  int demos = 0;                        // in the merged file (0 for a job-array task)
  int skipped = 0;                      // demos that failed physically
  int64_t frames = 0;                   // in the merged file
  int reached_180 = 0;                  // merged demos that turned past 180 deg
  int computed_blocks = 0;              // demo blocks this process computed
  bool merged = false;                  // this process wrote the output file
};

/// Makes the demonstrations' factory once the openings are known.
using DpmFactoryMaker = std::function<DpmDemoFactory(const std::map<std::string, int>& openings)>;

/// Collects config.demos demonstrations into `out`. `fingerprint` adds what else decides the bytes
/// (e.g. a randomization spec); `make_factory` defaults to SimDemoFactory. Every process of the group
/// calls it. Throws ConfigError for a bad or foreign block (naming the file; nothing is merged).
DpmShardedCollectResult CollectDemonstrationsToFile(const DpmCollectConfig& config, const std::string& out,
                                                    const scale::ShardedRunOptions& run,
                                                    const nlohmann::json& fingerprint = nlohmann::json::object(),
                                                    const DpmFactoryMaker& make_factory = {},
                                                    const DpmCollectProgress& progress = {});

/// The merge alone: the demo blocks of `dir` (checked) into `out`, in index order.
/// Fills result.demos, skipped, frames, reached_180.
void MergeDemoBlocks(const scale::BlockDirectory& dir, const scale::BlockPlan& plan, const std::string& out,
                     uint64_t collect_seed, DpmShardedCollectResult& result);

}  // namespace slip

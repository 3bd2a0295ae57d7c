#include "engine/scale/sharded_run.h"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#include "engine/core/config_error.h"

namespace slip::scale {

BlockMode ModeOf(const ShardedRunOptions& o) {
  const int modes = (o.resume ? 1 : 0) + (!o.blocks.empty() ? 1 : 0) + (o.merge_only ? 1 : 0);
  if (modes > 1) throw ConfigError("--resume, --blocks and --merge: give at most one of them");
  if (o.resume) return BlockMode::kResume;
  if (!o.blocks.empty()) return BlockMode::kSelected;
  if (o.merge_only) return BlockMode::kMergeOnly;
  return BlockMode::kFresh;
}

int ThreadsPerProcess(int requested) {
  if (requested > 0) return requested;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // processes sharing this machine (Open MPI, Slurm)
  int local = 1;
  for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "SLURM_NTASKS_PER_NODE", "MPI_LOCALNRANKS"})
    if (const char* v = std::getenv(name)) {
      local = std::max(1, std::atoi(v));
      break;
    }
  return std::max(1, cores / local);
}

std::string BlockDirFor(const ShardedRunOptions& o, const std::string& output) {
  return o.block_dir.empty() ? output + ".blocks" : o.block_dir;
}

}  // namespace slip::scale

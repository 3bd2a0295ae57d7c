#pragma once
// What a user says about spreading one command over processes and blocks (the CLI's --resume,
// --blocks, --merge, --block-size, --block-dir, --keep-blocks), and the block folder it opens.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scale/block_directory.h"
#include "engine/scale/process_group.h"

namespace slip::scale {

struct ShardedRunOptions {
  std::string block_dir;     // "" = OUTPUT.blocks
  int block_size = 0;        // items per block; 0 = the command's default
  bool resume = false;       // reuse the whole blocks of a killed run
  std::string blocks;        // "": all blocks; else only these (a job-array task): no merge
  bool merge_only = false;   // compute nothing, merge the blocks (the job array's last job)
  bool keep_blocks = false;  // keep the block folder after the merge
  int threads = 0;           // worker threads per process; 0 = this machine's cores / processes on it
};

/// The block mode the options ask for (ConfigError for contradicting ones).
BlockMode ModeOf(const ShardedRunOptions& options);

/// Worker threads per process: `requested`, or the cores shared among the processes on this machine.
int ThreadsPerProcess(int requested);

/// The folder the blocks of `output` go to.
std::string BlockDirFor(const ShardedRunOptions& options, const std::string& output);

}  // namespace slip::scale

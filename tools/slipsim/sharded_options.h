#pragma once
// The scale-out options every sharded command shares (README "Scaling out"): --resume, --blocks,
// --merge, --block-size, --block-dir, --keep-blocks.

#include <CLI/CLI.hpp>

#include "engine/scale/sharded_run.h"

namespace slip::cli {

void AddShardedRunOptions(CLI::App* cmd, scale::ShardedRunOptions& options, int default_block_size);

/// Whether this process prints the command's summary (rank 0, or the only process).
bool PrintsSummary();

}  // namespace slip::cli

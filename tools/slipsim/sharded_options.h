#pragma once
// The scale-out options every sharded command shares (README "Scaling out"): --resume, --blocks,
// --merge, --block-size, --block-dir, --keep-blocks.

#include <CLI/CLI.hpp>

#include <string>

#include "engine/scale/sharded_run.h"

namespace slip::cli {

void AddShardedRunOptions(CLI::App* cmd, scale::ShardedRunOptions& options, int default_block_size);

/// Throws ConfigError unless `path` can be written (its folder exists and is writable; an existing
/// file is writable); creates nothing, so a run that fails leaves no empty output behind.
void CheckOutputWritable(const std::string& path);

/// Whether this process prints the command's summary (rank 0, or the only process).
bool PrintsSummary();

}  // namespace slip::cli

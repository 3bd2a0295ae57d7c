#include "tools/slipsim/sharded_options.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

#include "engine/core/config_error.h"

#include "engine/scale/process_group.h"

namespace slip::cli {

void AddShardedRunOptions(CLI::App* cmd, scale::ShardedRunOptions& o, int default_block_size) {
  cmd->add_option("--block-size", o.block_size, fmt::format("Items per block (default {})", default_block_size))
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--block-dir", o.block_dir, "Folder for the blocks (default: the output's name + .blocks)");
  cmd->add_flag("--resume", o.resume, "Reuse the whole blocks a killed run left, compute only the missing ones");
  cmd->add_option("--blocks", o.blocks,
                  "Compute only these blocks (e.g. $SLURM_ARRAY_TASK_ID, 0-7, 0,3,5) and merge nothing: a job-array task");
  cmd->add_flag("--merge", o.merge_only, "Compute nothing: check the blocks and merge them (a job array's last job)");
  cmd->add_flag("--keep-blocks", o.keep_blocks, "Keep the block folder after the merge");
}

void CheckOutputWritable(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw ConfigError(path + ": cannot create the file (the folder does not exist)");
  const bool exists = fs::exists(p, ec);
  if (::access(exists ? path.c_str() : folder.c_str(), W_OK) != 0)
    throw ConfigError(path + ": cannot write the file (permission denied)");
}

bool PrintsSummary() { return scale::ProcessGroup::World().rank() == 0; }

}  // namespace slip::cli

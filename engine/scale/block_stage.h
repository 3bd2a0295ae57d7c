#pragma once
// One stage of a sharded run. Its missing blocks (no file yet; rank 0 looks, so every process sees the
// same list) are dealt to the processes round robin in block order; each process runs its blocks'
// items on its worker threads and writes a block to its own file as soon as the block's last item is
// done. Which process or thread ran an item never shows in the result: every item draws its randomness
// from its own index, and blocks are read back in block order. An error on any process stops every
// process with the same message.

#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scale/block_directory.h"
#include "engine/scale/block_plan.h"
#include "engine/scale/process_group.h"

namespace slip::scale {

struct StageOptions {
  int threads = 1;                                    // worker threads in this process
  std::optional<std::vector<int>> selected;           // only these blocks (a job-array task); none = all
  std::function<void(int done, int total)> progress;  // this process's items
};

/// The blocks of `plan` this process computes: the missing ones (of `selected`) dealt round robin.
std::vector<int> BlocksToCompute(ProcessGroup& group, const BlockDirectory& dir, const std::string& stage,
                                 const std::string& extension, const BlockPlan& plan,
                                 const std::optional<std::vector<int>>& selected);

/// Runs item(i) for every item of `blocks` on `threads` workers and block_done(k) after the last item
/// of block k (on the worker that finished it). The first exception is rethrown once all stop.
void RunItemsOfBlocks(const BlockPlan& plan, const std::vector<int>& blocks, int threads,
                      const std::function<void(int)>& item, const std::function<void(int)>& block_done,
                      const std::function<void(int, int)>& progress);

/// Runs fn; if it threw on any process, every process throws ConfigError with the lowest rank's message.
void AgreeOnErrors(ProcessGroup& group, const std::function<void()>& fn);

/// Computes this process's missing blocks of `stage`: compute(i) per item, write(temp_path, range,
/// items) per block (into the temporary file), then the rename. Returns once every process is done.
template <typename Item>
void ComputeBlocks(ProcessGroup& group, BlockDirectory& dir, const std::string& stage, const std::string& extension,
                   const BlockPlan& plan, const StageOptions& options, const std::function<Item(int)>& compute,
                   const std::function<void(const std::string&, const BlockRange&, std::vector<Item>&)>& write) {
  dir.DescribeStage(stage, plan, extension);
  const std::vector<int> mine = BlocksToCompute(group, dir, stage, extension, plan, options.selected);
  std::mutex mutex;  // guards `pending` and serializes the writes (HDF5 is not thread-safe here)
  std::map<int, std::vector<std::optional<Item>>> pending;
  for (int k : mine) pending[k].resize(static_cast<size_t>(plan.Block(k).count));
  AgreeOnErrors(group, [&] {
    RunItemsOfBlocks(
        plan, mine, options.threads,
        [&](int i) {
          Item result = compute(i);
          const int k = i / plan.block_size();
          std::lock_guard<std::mutex> lock(mutex);
          pending[k][static_cast<size_t>(i - plan.Block(k).first)] = std::move(result);
        },
        [&](int k) {
          std::lock_guard<std::mutex> lock(mutex);
          std::vector<Item> items;
          for (auto& r : pending[k]) items.push_back(std::move(*r));
          pending.erase(k);
          const std::string path = dir.BlockPath(stage, k, extension), temp = dir.TempPath(path);
          write(temp, plan.Block(k), items);
          dir.Commit(temp, path);
        },
        options.progress);
  });
  group.Barrier();
}

/// A stage whose items are JSON values: computes the missing blocks (as above, JSON block files) and
/// returns every item in index order on every process, each block checked (this run's fingerprint,
/// stage, range; a missing or truncated file is an error naming it). Without a directory, all items
/// are computed here in memory. With options.selected (a job-array task) nothing is read back: {}.
std::vector<nlohmann::json> RunJsonStage(ProcessGroup& group, BlockDirectory* dir, const std::string& stage,
                                         const BlockPlan& plan, const StageOptions& options,
                                         const std::function<nlohmann::json(int)>& compute);

/// Reads one JSON block file of `stage` back (checked as above); returns its items.
std::vector<nlohmann::json> ReadJsonBlock(const BlockDirectory& dir, const std::string& stage, const BlockRange& range);

}  // namespace slip::scale

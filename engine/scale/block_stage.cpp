#include "engine/scale/block_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <thread>

#include "engine/core/config_error.h"

namespace slip::scale {
namespace {

constexpr const char* kJsonBlockFormat = "slipsim-block";

}  // namespace

std::vector<int> BlocksToCompute(ProcessGroup& group, const BlockDirectory& dir, const std::string& stage,
                                 const std::string& extension, const BlockPlan& plan,
                                 const std::optional<std::vector<int>>& selected) {
  // rank 0 decides which are missing, so that every process deals the same list
  nlohmann::json missing = nlohmann::json::array();
  if (group.rank() == 0) {
    std::vector<int> wanted = selected ? *selected : std::vector<int>{};
    if (!selected)
      for (int k = 0; k < plan.blocks(); ++k) wanted.push_back(k);
    if (dir.mode() != BlockMode::kMergeOnly)
      for (int k : wanted)
        if (!BlockDirectory::Exists(dir.BlockPath(stage, k, extension))) missing.push_back(k);
  }
  missing = nlohmann::json::parse(group.Broadcast(missing.dump()));
  std::vector<int> mine;
  for (size_t n = 0; n < missing.size(); ++n)
    if (static_cast<int>(n % static_cast<size_t>(group.size())) == group.rank()) mine.push_back(missing[n].get<int>());
  return mine;
}

void RunItemsOfBlocks(const BlockPlan& plan, const std::vector<int>& blocks, int threads,
                      const std::function<void(int)>& item, const std::function<void(int)>& block_done,
                      const std::function<void(int, int)>& progress) {
  std::vector<int> items;
  std::vector<std::atomic<int>> left(blocks.size());
  for (size_t b = 0; b < blocks.size(); ++b) {
    const BlockRange r = plan.Block(blocks[b]);
    left[b] = r.count;
    for (int i = r.first; i < r.first + r.count; ++i) items.push_back(i);
  }
  // the position of each item's block in `blocks`
  std::vector<size_t> block_of(items.size());
  for (size_t b = 0, n = 0; b < blocks.size(); ++b)
    for (int c = 0; c < plan.Block(blocks[b]).count; ++c) block_of[n++] = b;
  for (size_t b = 0; b < blocks.size(); ++b)
    if (plan.Block(blocks[b]).count == 0) block_done(blocks[b]);
  const int total = static_cast<int>(items.size());
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex mutex;
  auto worker = [&] {
    for (int n = next++; n < total && !stop; n = next++) {
      try {
        item(items[static_cast<size_t>(n)]);
        const size_t b = block_of[static_cast<size_t>(n)];
        if (--left[b] == 0) block_done(blocks[b]);
        const int d = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(mutex);
          progress(d, total);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, std::min(threads, total)); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void AgreeOnErrors(ProcessGroup& group, const std::function<void()>& fn) {
  std::string own;
  try {
    fn();
  } catch (const std::exception& e) {
    own = e.what();
    if (own.empty()) own = "an unnamed error";
  }
  const std::string first = group.FirstError(own);
  if (!first.empty()) throw ConfigError(first);
}

std::vector<nlohmann::json> ReadJsonBlock(const BlockDirectory& dir, const std::string& stage, const BlockRange& range) {
  const std::string path = dir.BlockPath(stage, range.index, "json");
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": missing block (compute it: rerun with --resume, or --blocks " +
                             std::to_string(range.index) + ")");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw ConfigError(path + ": not a whole JSON block (truncated or damaged)");
  }
  if (!j.is_object() || j.value("format", "") != kJsonBlockFormat) throw ConfigError(path + ": not a slipsim block");
  dir.CheckFingerprint(path, j.value("fingerprint", nlohmann::json()));
  if (j.value("stage", "") != stage || j.value("block", -1) != range.index || j.value("first", -1) != range.first ||
      !j.contains("items") || !j.at("items").is_array() || static_cast<int>(j.at("items").size()) != range.count)
    throw ConfigError(fmt::format("{}: not block {} of stage {} (items {}..{})", path, range.index, stage, range.first,
                                  range.first + range.count - 1));
  return j.at("items").get<std::vector<nlohmann::json>>();
}

std::vector<nlohmann::json> RunJsonStage(ProcessGroup& group, BlockDirectory* dir, const std::string& stage,
                                         const BlockPlan& plan, const StageOptions& options,
                                         const std::function<nlohmann::json(int)>& compute) {
  std::vector<nlohmann::json> out(static_cast<size_t>(plan.items()));
  if (dir == nullptr) {
    std::vector<int> all;
    for (int k = 0; k < plan.blocks(); ++k) all.push_back(k);
    RunItemsOfBlocks(plan, all, options.threads, [&](int i) { out[static_cast<size_t>(i)] = compute(i); },
                     [](int) {}, options.progress);
    return out;
  }
  ComputeBlocks<nlohmann::json>(group, *dir, stage, "json", plan, options, compute,
                                [&](const std::string& temp, const BlockRange& r, std::vector<nlohmann::json>& items) {
                                  std::ofstream f(temp);
                                  f << nlohmann::json{{"format", kJsonBlockFormat}, {"stage", stage},
                                                      {"block", r.index}, {"first", r.first}, {"count", r.count},
                                                      {"fingerprint", dir->fingerprint()}, {"items", items}}
                                           .dump()
                                    << "\n";
                                  if (!f) throw ConfigError(temp + ": cannot write the block");
                                });
  if (options.selected) return {};  // a job-array task's own blocks: the merge job reads them
  AgreeOnErrors(group, [&] {
    for (int k = 0; k < plan.blocks(); ++k) {
      const BlockRange r = plan.Block(k);
      const std::vector<nlohmann::json> items = ReadJsonBlock(*dir, stage, r);
      std::copy(items.begin(), items.end(), out.begin() + r.first);
    }
  });
  return out;
}

}  // namespace slip::scale

#include "engine/scale/block_plan.h"

#include <algorithm>
#include <fmt/format.h>

#include "engine/core/config_error.h"

namespace slip::scale {
namespace {

// a whole non-negative number, or -1
int ParseIndex(const std::string& s) {
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stoi(s);
}

}  // namespace

BlockPlan::BlockPlan(int items, int block_size) : items_(items), block_size_(block_size) {
  if (items < 0) throw ConfigError(fmt::format("blocks: {} items: must not be negative", items));
  if (block_size < 1) throw ConfigError(fmt::format("--block-size {}: must be at least 1", block_size));
}

BlockRange BlockPlan::Block(int k) const {
  const int first = k * block_size_;
  return {k, first, std::max(0, std::min(block_size_, items_ - first))};
}

std::vector<int> ParseBlockSelection(const std::string& spec, int blocks, const std::string& option) {
  std::vector<int> out;
  auto bad = [&](const std::string& part, const std::string& why) {
    throw ConfigError(fmt::format("{} '{}': {}: {} (blocks are 0..{})", option, spec, part, why, blocks - 1));
  };
  size_t start = 0;
  for (;;) {
    const size_t comma = spec.find(',', start);
    const std::string part = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const size_t dash = part.find('-');
    const int lo = ParseIndex(part.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : ParseIndex(part.substr(dash + 1));
    if (lo < 0 || hi < 0) bad(part, "expected N or N-M");
    if (hi < lo) bad(part, "the range runs backwards");
    if (hi >= blocks) bad(part, fmt::format("block {} does not exist", hi));
    for (int k = lo; k <= hi; ++k) out.push_back(k);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace slip::scale

#pragma once
// A run's work cut into blocks: items 0..items-1 (demonstrations, trials, objects, configurations) in
// consecutive blocks of block_size (the last one shorter). A block is the unit that is computed,
// written to its own file and redone on resume.

#include <string>
#include <vector>

namespace slip::scale {

struct BlockRange {
  int index = 0;  // the block's number
  int first = 0;  // its first item
  int count = 0;  // items in it
};

class BlockPlan {
 public:
  /// Throws ConfigError unless items >= 0 and block_size >= 1.
  BlockPlan(int items, int block_size);
  int items() const { return items_; }
  int block_size() const { return block_size_; }
  int blocks() const { return (items_ + block_size_ - 1) / block_size_; }
  BlockRange Block(int k) const;

 private:
  int items_ = 0, block_size_ = 1;
};

/// "3", "0-7", "0-3,8,10-11" (as Slurm's --array writes them) -> sorted, unique block numbers, each
/// below `blocks`; ConfigError naming `option` for anything else.
std::vector<int> ParseBlockSelection(const std::string& spec, int blocks, const std::string& option);

}  // namespace slip::scale

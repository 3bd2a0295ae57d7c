#include "engine/scale/block_stage.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/core/config_error.h"

namespace slip::scale {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const nlohmann::json kRun{{"command", "test"}, {"seed", 1}};

nlohmann::json Square(int i) { return nlohmann::json{{"i", i}, {"square", i * i}, {"third", i / 3.0}}; }

class BlockStageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slip_block_stage_" + std::string(
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(RunItemsOfBlocks, RunsEveryItemOnceAndEachBlockAfterItsLastItem) {
  const BlockPlan plan(23, 5);
  std::vector<std::atomic<int>> runs(23);
  std::vector<int> done_blocks;
  std::mutex m;
  RunItemsOfBlocks(
      plan, {0, 2, 4}, 3, [&](int i) { ++runs[static_cast<size_t>(i)]; },
      [&](int k) {
        std::lock_guard<std::mutex> lock(m);
        for (int i = plan.Block(k).first; i < plan.Block(k).first + plan.Block(k).count; ++i)
          EXPECT_EQ(runs[static_cast<size_t>(i)], 1) << "block " << k << " done before item " << i;
        done_blocks.push_back(k);
      },
      {});
  for (int i = 0; i < 23; ++i) EXPECT_EQ(runs[static_cast<size_t>(i)], (i / 5) % 2 == 0 ? 1 : 0) << i;
  std::sort(done_blocks.begin(), done_blocks.end());
  EXPECT_EQ(done_blocks, (std::vector<int>{0, 2, 4}));
}

TEST(RunItemsOfBlocks, TheFirstErrorComesBack) {
  EXPECT_THROW(RunItemsOfBlocks(BlockPlan(10, 2), {0, 1, 2, 3, 4}, 2,
                                [](int i) {
                                  if (i == 3) throw std::runtime_error("item 3");
                                },
                                [](int) {}, {}),
               std::runtime_error);
}

TEST_F(BlockStageTest, BlocksGiveTheInMemoryResultsAndResumeComputesOnlyWhatIsMissing) {
  const BlockPlan plan(20, 6);
  StageOptions options;
  options.threads = 2;
  const std::vector<nlohmann::json> memory = RunJsonStage(ProcessGroup::World(), nullptr, "squares", plan, options, Square);
  std::atomic<int> computed{0};
  const auto counted = [&](int i) {
    ++computed;
    return Square(i);
  };
  {
    BlockDirectory dir(ProcessGroup::World(), dir_.string(), kRun, BlockMode::kFresh);
    EXPECT_EQ(RunJsonStage(ProcessGroup::World(), &dir, "squares", plan, options, counted), memory);
    EXPECT_EQ(computed, 20);
  }
  fs::remove(dir_ / "squares_00001.json");
  computed = 0;
  BlockDirectory dir(ProcessGroup::World(), dir_.string(), kRun, BlockMode::kResume);
  EXPECT_EQ(RunJsonStage(ProcessGroup::World(), &dir, "squares", plan, options, counted), memory);
  EXPECT_EQ(computed, 6);  // block 1 alone
}

TEST_F(BlockStageTest, ASelectionComputesOnlyItsBlocksAndReadsNothingBack) {
  const BlockPlan plan(20, 6);
  StageOptions options;
  options.selected = std::vector<int>{2};
  BlockDirectory dir(ProcessGroup::World(), dir_.string(), kRun, BlockMode::kSelected);
  EXPECT_TRUE(RunJsonStage(ProcessGroup::World(), &dir, "squares", plan, options, Square).empty());
  EXPECT_TRUE(fs::exists(dir_ / "squares_00002.json"));
  EXPECT_FALSE(fs::exists(dir_ / "squares_00000.json"));
}

TEST_F(BlockStageTest, ATruncatedOrForeignBlockIsAnErrorNamingTheFile) {
  const BlockPlan plan(4, 2);
  StageOptions options;
  {
    BlockDirectory dir(ProcessGroup::World(), dir_.string(), kRun, BlockMode::kFresh);
    RunJsonStage(ProcessGroup::World(), &dir, "squares", plan, options, Square);
  }
  const std::string block = (dir_ / "squares_00001.json").string();
  const auto merge_error = [&] {
    BlockDirectory dir(ProcessGroup::World(), dir_.string(), kRun, BlockMode::kMergeOnly);
    try {
      RunJsonStage(ProcessGroup::World(), &dir, "squares", plan, options, Square);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  fs::resize_file(block, fs::file_size(block) / 2);
  EXPECT_THAT(merge_error(), HasSubstr(block + ": not a whole JSON block"));
  nlohmann::json foreign{{"format", "slipsim-block"}, {"stage", "squares"}, {"block", 1}, {"first", 2}, {"count", 2},
                         {"fingerprint", {{"command", "test"}, {"seed", 2}}}, {"items", {Square(2), Square(3)}}};
  std::ofstream(block) << foreign.dump();
  EXPECT_THAT(merge_error(), HasSubstr(block + ": a block of another run: seed: 2 there, 1 here"));
  fs::remove(block);
  EXPECT_THAT(merge_error(), HasSubstr(block + ": missing block"));
}

}  // namespace
}  // namespace slip::scale

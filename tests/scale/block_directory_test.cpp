#include "engine/scale/block_directory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/config_error.h"

namespace slip::scale {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class BlockDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("slip_block_dir_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir() const { return dir_.string(); }
  fs::path dir_;
};

const nlohmann::json kRun{{"command", "collect"}, {"seed", 1}, {"ranges", {{"tilt", 0.5}}}};

TEST(FingerprintDifference, NamesTheFirstDifferingKeyNestedOrNot) {
  EXPECT_EQ(FingerprintDifference(kRun, kRun), "");
  nlohmann::json other = kRun;
  other["seed"] = 2;
  EXPECT_EQ(FingerprintDifference(other, kRun), "seed: 2 there, 1 here");
  other = kRun;
  other["ranges"]["tilt"] = 1.0;
  EXPECT_EQ(FingerprintDifference(other, kRun), "ranges.tilt: 1.0 there, 0.5 here");
  other = kRun;
  other["extra"] = true;
  EXPECT_EQ(FingerprintDifference(other, kRun), "extra: true there, (none) here");
}

TEST_F(BlockDirectoryTest, CreatesTheFolderWithItsManifest) {
  BlockDirectory d(ProcessGroup::World(), dir(), kRun, BlockMode::kFresh);
  d.DescribeStage("demos", BlockPlan(10, 4), "h5");
  std::ifstream in(dir() + "/manifest.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m.at("fingerprint"), kRun);
  EXPECT_EQ(m.at("stages").at("demos").at("blocks"), 3);
  EXPECT_EQ(m.at("stages").at("demos").at("files").at(2), "demos_00002.h5");
  EXPECT_EQ(d.BlockPath("demos", 2, "h5"), dir() + "/demos_00002.h5");
}

TEST_F(BlockDirectoryTest, AFreshRunRefusesAnEarlierRunsBlocksAndResumeReusesThem) {
  {
    BlockDirectory d(ProcessGroup::World(), dir(), kRun, BlockMode::kFresh);
    std::ofstream(d.BlockPath("demos", 0, "h5")) << "x";
  }
  try {
    BlockDirectory again(ProcessGroup::World(), dir(), kRun, BlockMode::kFresh);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--resume"));
  }
  EXPECT_NO_THROW(BlockDirectory(ProcessGroup::World(), dir(), kRun, BlockMode::kResume));
}

TEST_F(BlockDirectoryTest, AManifestOfAnotherRunIsAnErrorNamingItAndTheSetting) {
  { BlockDirectory d(ProcessGroup::World(), dir(), kRun, BlockMode::kFresh); }
  nlohmann::json other = kRun;
  other["seed"] = 7;
  try {
    BlockDirectory d(ProcessGroup::World(), dir(), other, BlockMode::kResume);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("manifest.json"));
    EXPECT_THAT(e.what(), HasSubstr("seed: 1 there, 7 here"));
  }
}

TEST_F(BlockDirectoryTest, MergeOnlyNeedsAManifestAndResumeDropsTemporaries) {
  EXPECT_THROW(BlockDirectory(ProcessGroup::World(), dir(), kRun, BlockMode::kMergeOnly), ConfigError);
  { BlockDirectory d(ProcessGroup::World(), dir(), kRun, BlockMode::kFresh); }
  std::ofstream(dir() + "/demos_00001.h5.tmp.123.4") << "half";
  BlockDirectory d(ProcessGroup::World(), dir(), kRun, BlockMode::kResume);
  EXPECT_FALSE(fs::exists(dir() + "/demos_00001.h5.tmp.123.4"));
  d.Remove();
  EXPECT_FALSE(fs::exists(dir()));
}

}  // namespace
}  // namespace slip::scale

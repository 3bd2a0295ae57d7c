#include "engine/scale/block_plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/config_error.h"

namespace slip::scale {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(BlockPlan, CutsItemsIntoBlocksWithAShortLastOne) {
  const BlockPlan plan(10, 4);
  EXPECT_EQ(plan.blocks(), 3);
  EXPECT_EQ(plan.Block(0).first, 0);
  EXPECT_EQ(plan.Block(0).count, 4);
  EXPECT_EQ(plan.Block(2).first, 8);
  EXPECT_EQ(plan.Block(2).count, 2);
  EXPECT_EQ(BlockPlan(8, 4).blocks(), 2);
  EXPECT_EQ(BlockPlan(0, 4).blocks(), 0);
  EXPECT_THROW(BlockPlan(5, 0), ConfigError);
}

TEST(BlockSelection, ReadsSlurmStyleLists) {
  EXPECT_THAT(ParseBlockSelection("3", 8, "--blocks"), ElementsAre(3));
  EXPECT_THAT(ParseBlockSelection("0-2,5,4-5", 8, "--blocks"), ElementsAre(0, 1, 2, 4, 5));
}

TEST(BlockSelection, RejectsWhatIsNoBlockList) {
  for (const char* bad : {"", "x", "3-1", "8", "1-9", "1,,2", "-3", "2-"}) {
    try {
      ParseBlockSelection(bad, 8, "--blocks");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--blocks")) << bad;
      EXPECT_THAT(e.what(), HasSubstr("blocks are 0..7")) << bad;
    }
  }
}

}  // namespace
}  // namespace slip::scale

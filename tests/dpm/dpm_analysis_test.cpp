// The analysis' statistics against hand-computed values; the paper's sigma table.

#include "engine/dpm/dpm_analysis.h"

#include <gtest/gtest.h>

namespace slip {
namespace {

TEST(DpmAnalysisTest, ErrorStatisticsAreLinearQuantilesOfTheSortedErrors) {
  // errors -2..+2 given out of order: mean 0, MAE 1.2, quantiles interpolate between ranks
  const DpmErrorStats s = DpmErrorStatistics({1.0, -2.0, 0.0, 2.0, -1.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, 0.0);
  EXPECT_DOUBLE_EQ(s.mae, 1.2);
  EXPECT_DOUBLE_EQ(s.median, 0.0);
  EXPECT_DOUBLE_EQ(s.q25, -1.0);
  EXPECT_DOUBLE_EQ(s.q75, 1.0);
  EXPECT_DOUBLE_EQ(s.q05, -1.8);   // rank 0.2 between -2 and -1
  EXPECT_DOUBLE_EQ(s.q95, 1.8);
  const DpmErrorStats empty = DpmErrorStatistics({});
  EXPECT_EQ(empty.count, 0);
  EXPECT_DOUBLE_EQ(empty.mae, 0.0);
}

TEST(DpmAnalysisTest, PaperSigmaPerTarget) {
  EXPECT_DOUBLE_EQ(PaperSigmaDeg(20), 6.04);
  EXPECT_DOUBLE_EQ(PaperSigmaDeg(90 - 10), 2.40);
  EXPECT_DOUBLE_EQ(PaperSigmaDeg(160), 10.30);
  EXPECT_DOUBLE_EQ(PaperSigmaDeg(90), -1.0);
}

}  // namespace
}  // namespace slip

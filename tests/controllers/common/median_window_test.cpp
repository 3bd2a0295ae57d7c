// MedianWindow: the median of the latest n values, the controllers' guard against the DPM's
// single-frame outliers.

#include "controllers/common/median_window.h"

#include <gtest/gtest.h>

namespace slip {
namespace {

TEST(MedianWindowTest, ASingleOutlierDoesNotReachTheMedianOfThree) {
  MedianWindow w(3);
  w.Push(1.0);
  w.Push(1.1);
  w.Push(9.0);  // one frame's outlier
  EXPECT_DOUBLE_EQ(w.Median(), 1.1);
  w.Push(1.2);  // 9.0 stays in the window: 1.1, 9.0, 1.2
  EXPECT_DOUBLE_EQ(w.Median(), 1.2);
  w.Push(1.3);  // 9.0 still there: 9.0, 1.2, 1.3
  EXPECT_DOUBLE_EQ(w.Median(), 1.3);
  w.Push(1.4);  // 9.0 has left
  EXPECT_DOUBLE_EQ(w.Median(), 1.3);
}

TEST(MedianWindowTest, SizeOneIsTheLatestValue) {
  MedianWindow w(1);
  for (double v : {3.0, -2.0, 7.5}) {
    w.Push(v);
    EXPECT_DOUBLE_EQ(w.Median(), v);
  }
}

TEST(MedianWindowTest, BeforeTheWindowFillsItIsTheMedianOfWhatCameAndEmptyIsZero) {
  MedianWindow w(5);
  EXPECT_TRUE(w.empty());
  EXPECT_DOUBLE_EQ(w.Median(), 0.0);
  w.Push(4.0);
  EXPECT_DOUBLE_EQ(w.Median(), 4.0);
  w.Push(2.0);  // an even count gives the upper of the two middle values
  EXPECT_DOUBLE_EQ(w.Median(), 4.0);
  w.Push(3.0);
  EXPECT_DOUBLE_EQ(w.Median(), 3.0);
  w.Reset();
  EXPECT_TRUE(w.empty());
  w.Push(-1.0);
  EXPECT_DOUBLE_EQ(w.Median(), -1.0);
}

TEST(MedianWindowTest, SizesOutsideOneToMaxAreClamped) {
  EXPECT_EQ(MedianWindow(0).size(), 1);
  EXPECT_EQ(MedianWindow(MedianWindow::kMax + 4).size(), MedianWindow::kMax);
  MedianWindow w(MedianWindow::kMax);
  for (int i = 0; i < 40; ++i) w.Push(i);
  // the latest 15 values are 25..39
  EXPECT_DOUBLE_EQ(w.Median(), 32.0);
}

}  // namespace
}  // namespace slip

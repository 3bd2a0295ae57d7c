// Taxel layout: index convention and centred grid geometry.

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/tactile/taxel_layout.h"

namespace slip {
namespace {

TEST(TaxelLayoutTest, RobotiqGridIsCentredRowMajorFromMinusXMinusY) {
  const TaxelLayout l = RobotiqTaxelLayout();
  EXPECT_EQ(l.rows, 7);
  EXPECT_EQ(l.cols, 4);
  // index 0: row 0 (-y), col 0 (-x); index 3: last column; index 4: next row
  EXPECT_NEAR(l.centre[0].x(), -1.5 * 0.0055, 1e-15);
  EXPECT_NEAR(l.centre[0].y(), -3.0 * 0.0375 / 7.0, 1e-15);
  EXPECT_NEAR(l.centre[3].x(), 1.5 * 0.0055, 1e-15);
  EXPECT_NEAR(l.centre[3].y(), l.centre[0].y(), 1e-15);
  EXPECT_NEAR(l.centre[4].x(), l.centre[0].x(), 1e-15);
  EXPECT_NEAR(l.centre[4].y() - l.centre[0].y(), 0.0375 / 7.0, 1e-15);
  EXPECT_NEAR(l.centre[27].x(), 1.5 * 0.0055, 1e-15);
  EXPECT_NEAR(l.centre[27].y(), 3.0 * 0.0375 / 7.0, 1e-15);
  EXPECT_EQ(l.Index(6, 3), 27);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& c : l.centre) sum += c;
  EXPECT_NEAR(sum.norm(), 0.0, 1e-15);
}

TEST(TaxelLayoutTest, GridNeedsTwentyEightTaxelsAndPositivePitch) {
  EXPECT_NO_THROW(MakeGridLayout(4, 7, 0.005, 0.005));
  EXPECT_THROW(MakeGridLayout(6, 4, 0.005, 0.005), std::invalid_argument);
  EXPECT_THROW(MakeGridLayout(7, 4, 0.0, 0.005), std::invalid_argument);
  EXPECT_THROW(MakeGridLayout(7, 4, 0.005, -0.005), std::invalid_argument);
}

}  // namespace
}  // namespace slip

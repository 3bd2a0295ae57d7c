// Static array physics: indentation, force balance, patch shape and orientation, no-contact cases.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/tactile/taxel_forces.h"
#include "tests/tactile/cylinder_contact.h"

namespace slip {
namespace {

using testing::AxisDifferenceDeg;
using testing::CylinderContact;
using testing::PrincipalAxis;

constexpr double kRadius = 0.016;  // [m] Training B's surface radius
constexpr double kDeg = M_PI / 180.0;

class TaxelForcesTest : public ::testing::Test {
 protected:
  std::array<double, kTaxelsPerPad> Forces(const PadContactInput& in, bool expect_contact = true) {
    std::array<double, kTaxelsPerPad> f;
    f.fill(-1.0);
    EXPECT_EQ(ComputeTaxelForces(layout_, elastomer_, in, f), expect_contact);
    return f;
  }
  static double Sum(const std::array<double, kTaxelsPerPad>& f) {
    double s = 0.0;
    for (double v : f) s += v;
    return s;
  }
  TaxelLayout layout_ = RobotiqTaxelLayout();
  ElastomerSettings elastomer_;
};

TEST_F(TaxelForcesTest, IndentationFollowsTheChosenModel) {
  // hertz, k = 1e6 N/m^1.5: delta = 0.1 mm * F^(2/3)
  EXPECT_NEAR(ElastomerIndentation(elastomer_, 1.0), 1e-4, 1e-15);
  EXPECT_NEAR(ElastomerIndentation(elastomer_, 8.0), 4e-4, 1e-15);
  EXPECT_EQ(ElastomerIndentation(elastomer_, 0.0), 0.0);
  EXPECT_EQ(ElastomerIndentation(elastomer_, -3.0), 0.0);
  ElastomerSettings linear;
  linear.model = IndentationModel::kLinear;
  linear.stiffness = 1e4;  // [N/m]
  EXPECT_NEAR(ElastomerIndentation(linear, 2.0), 2e-4, 1e-15);
}

TEST_F(TaxelForcesTest, TaxelForcesSumToTheNormalForce) {
  for (double force : {1.0, 2.0, 5.0, 10.0, 20.0, 35.0, 50.0}) {
    for (double phi_deg : {0.0, 20.0, 45.0, 90.0, 160.0}) {
      for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.004, -0.011)}) {
        PadContactInput in = CylinderContact(layout_, kRadius, phi_deg * kDeg, force, offset);
        for (double& g : in.gap) g -= 0.0005;  // the solver's penetration shifts every gap
        const auto f = Forces(in);
        EXPECT_NEAR(Sum(f), force, 1e-9) << force << " N at " << phi_deg << " deg";
        for (double v : f) EXPECT_GE(v, 0.0);
      }
    }
  }
}

TEST_F(TaxelForcesTest, NoContactGivesAnEmptyImage) {
  // no force, though the surface touches
  auto f = Forces(CylinderContact(layout_, kRadius, 0.0, 0.0), false);
  EXPECT_EQ(Sum(f), 0.0);
  // force, but every ray misses
  f = Forces([] {
    PadContactInput in = PadContactInput::NoContact();
    in.normal_force = 10.0;
    return in;
  }(), false);
  EXPECT_EQ(Sum(f), 0.0);
  // force, but the surface is farther than delta + reach everywhere
  PadContactInput far = CylinderContact(layout_, kRadius, 0.0, 10.0);
  const double delta = ElastomerIndentation(elastomer_, 10.0);
  for (double& g : far.gap) g += delta + elastomer_.contact_reach + 1e-6;
  f = Forces(far, false);
  EXPECT_EQ(Sum(f), 0.0);
  // just within reach: contact
  for (double& g : far.gap) g -= 2e-6;
  EXPECT_NEAR(Sum(Forces(far)), 10.0, 1e-9);
}

TEST_F(TaxelForcesTest, ElongatedContactTurnsWithTheObject) {
  for (double phi_deg : {0.0, 45.0, 90.0, 135.0}) {
    const auto f = Forces(CylinderContact(layout_, kRadius, phi_deg * kDeg, 40.0));
    const double axis = PrincipalAxis(layout_, f);
    EXPECT_NEAR(AxisDifferenceDeg(axis, phi_deg * kDeg), 0.0, 10.0) << "phi " << phi_deg << " deg";
  }
}

TEST_F(TaxelForcesTest, PatchSitsWhereTheObjectTouches) {
  // a cylinder along x, shifted toward +y: the load moves to the high rows (row 0 is at -y)
  const auto f = Forces(CylinderContact(layout_, kRadius, 0.0, 20.0, Eigen::Vector2d(0.0, 0.012)));
  double high = 0.0, low = 0.0;
  for (int r = 0; r < layout_.rows; ++r)
    for (int c = 0; c < layout_.cols; ++c) (r >= 4 ? high : low) += f[layout_.Index(r, c)];
  EXPECT_GT(high, 0.9 * 20.0);
  EXPECT_LT(low, 0.1 * 20.0);
  // along y at x = +6 mm: the +x columns carry the load
  const auto g = Forces(CylinderContact(layout_, kRadius, 90.0 * kDeg, 20.0, Eigen::Vector2d(0.006, 0.0)));
  EXPECT_GT(g[layout_.Index(3, 3)], 3.0 * g[layout_.Index(3, 0)]);
}

TEST_F(TaxelForcesTest, ContactBetweenColumnsLoadsBothNeighbours) {
  // a light touch along y at x = 0 sits between columns 1 and 2: gap 0.24 mm there, delta only 0.1 mm
  const auto f = Forces(CylinderContact(layout_, kRadius, 90.0 * kDeg, 1.0));
  EXPECT_NEAR(Sum(f), 1.0, 1e-9);
  EXPECT_NEAR(f[layout_.Index(3, 1)], f[layout_.Index(3, 2)], 1e-12);
  EXPECT_GT(f[layout_.Index(3, 1)], 3.0 * f[layout_.Index(3, 0)]);
}

TEST_F(TaxelForcesTest, FlatContactIsUniformAndPatchGrowsWithForce) {
  PadContactInput flat = PadContactInput::NoContact();
  flat.gap.fill(-0.0002);
  flat.normal_force = 14.0;
  for (double v : Forces(flat)) EXPECT_NEAR(v, 0.5, 1e-12);

  // rms width across a cylinder along x [m]
  auto width = [&](double force) {
    const auto f = Forces(CylinderContact(layout_, kRadius, 0.0, force));
    double m2 = 0.0;
    for (int i = 0; i < kTaxelsPerPad; ++i) m2 += f[i] * layout_.centre[i].y() * layout_.centre[i].y() / force;
    return std::sqrt(m2);
  };
  EXPECT_GT(width(50.0), 1.5 * width(2.0));
}

TEST_F(TaxelForcesTest, CrosstalkSpreadsToNeighbours) {
  // a point-like touch at one taxel: without crosstalk only that taxel, with it the neighbours too
  PadContactInput point = PadContactInput::NoContact();
  point.gap[layout_.Index(3, 1)] = 0.0;
  point.normal_force = 0.5;
  ElastomerSettings sharp;
  sharp.spread_kernel = {0, 0, 0, 0, 1, 0, 0, 0, 0};
  std::array<double, kTaxelsPerPad> f;
  ASSERT_TRUE(ComputeTaxelForces(layout_, sharp, point, f));
  EXPECT_NEAR(f[layout_.Index(3, 1)], 0.5, 1e-12);
  EXPECT_EQ(f[layout_.Index(3, 2)], 0.0);
  const auto g = Forces(point);
  EXPECT_GT(g[layout_.Index(3, 2)], 0.0);
  EXPECT_GT(g[layout_.Index(4, 2)], 0.0);
  EXPECT_GT(g[layout_.Index(3, 2)], g[layout_.Index(4, 2)]);
  EXPECT_EQ(g[layout_.Index(3, 3)], 0.0);
}

}  // namespace
}  // namespace slip

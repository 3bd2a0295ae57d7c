// The analytic pivot model: pendulum period and energy without friction, the stick/slip threshold,
// monotonic slip time, a hand-computed Coulomb case, and the torsional patch formulas.

#include "engine/core/pivot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace slip {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// a 100 g object, COM 5 cm off the axis, I_com 1e-4 kg m^2
PivotParameters SmallObject() {
  PivotParameters p;
  p.mass = 0.1;
  p.com_distance = 0.05;
  p.inertia_about_axis = 1e-4 + 0.1 * 0.05 * 0.05;  // 3.5e-4
  p.torsional_limit_per_contact = 0.0;
  p.viscous = 0.0;
  p.contacts = 2;
  p.gravity = 9.81;
  return p;
}

// kinetic + potential energy with the potential m g d cos(theta) (highest at upright)
double Energy(const PivotParameters& p, double theta, double omega) {
  return 0.5 * p.inertia_about_axis * omega * omega + p.mass * p.gravity * p.com_distance * std::cos(theta);
}

TEST(PivotModelTest, SmallSwingAboutHangingMatchesPendulumPeriod) {
  const PivotParameters p = SmallObject();
  const double amplitude = 0.01;  // [rad] period grows by amplitude^2 / 16 = 6e-6: negligible
  const PivotTrajectory tr = SimulatePivot(p, kPi - amplitude, 0.0, 3.0, 1e-4);
  const double expected = 2.0 * kPi * std::sqrt(p.inertia_about_axis / (p.mass * p.gravity * p.com_distance));
  // upward crossings of the hanging angle, interpolated linearly
  std::vector<double> up;
  for (std::size_t k = 0; k + 1 < tr.times.size(); ++k) {
    const double a = tr.theta[k] - kPi, b = tr.theta[k + 1] - kPi;
    if (a < 0.0 && b >= 0.0) up.push_back(tr.times[k] + (tr.times[k + 1] - tr.times[k]) * (-a) / (b - a));
  }
  ASSERT_GE(up.size(), 3u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_NEAR(period / expected, 1.0, 1e-3);
  EXPECT_NEAR(period / expected, 1.0, 1e-5);  // the model is much better than the 0.1 % asked
}

TEST(PivotModelTest, EnergyIsConservedWithoutFriction) {
  const PivotParameters p = SmallObject();
  // a large swing from 10 deg: passes through hanging and back up towards upright repeatedly
  const PivotTrajectory tr = SimulatePivot(p, 10.0 * kDeg, 0.0, 10.0, 1e-3);
  const double e0 = Energy(p, tr.theta[0], tr.omega[0]);
  const double scale = p.mass * p.gravity * p.com_distance;  // energy range of the swing
  double worst = 0.0;
  for (std::size_t k = 0; k < tr.times.size(); ++k)
    worst = std::max(worst, std::abs(Energy(p, tr.theta[k], tr.omega[k]) - e0) / scale);
  EXPECT_LT(worst, 1e-6);
  EXPECT_FALSE(tr.stop_times.empty());  // the turning points were handled as events
  EXPECT_NEAR(tr.times.back(), 10.0, 1e-12);
  EXPECT_EQ(tr.times.size(), 10001u);
}

TEST(PivotModelTest, HoldsAboveTheCriticalTorqueAndSlipsJustBelow) {
  PivotParameters p = SmallObject();
  const double theta0 = 10.0 * kDeg;
  const double critical = CriticalTorsionalLimit(p, theta0);
  EXPECT_NEAR(critical, 0.1 * 9.81 * 0.05 * std::sin(theta0) / 2.0, 1e-15);

  p.torsional_limit_per_contact = 1.01 * critical;
  const PivotTrajectory held = SimulatePivot(p, theta0, 0.0, 5.0, 1e-3);
  for (std::size_t k = 0; k < held.times.size(); ++k) {
    ASSERT_EQ(held.theta[k], theta0);
    ASSERT_EQ(held.omega[k], 0.0);
    ASSERT_TRUE(held.sticking[k]);
  }
  EXPECT_TRUE(std::isnan(held.TimeToReach(90.0 * kDeg)));

  p.torsional_limit_per_contact = 0.99 * critical;
  const PivotTrajectory slips = SimulatePivot(p, theta0, 0.0, 5.0, 1e-3);
  EXPECT_FALSE(slips.sticking[1]);
  EXPECT_GT(slips.theta[1], theta0);
  EXPECT_TRUE(std::isfinite(slips.TimeToReach(90.0 * kDeg)));
}

TEST(PivotModelTest, ComesToRestWithoutChattering) {
  // a swing that friction ends: omega reaches 0 once, on the far side, and then stays at 0
  PivotParameters p = SmallObject();
  p.torsional_limit_per_contact = 0.45 * CriticalTorsionalLimit(p, kPi / 2.0);
  const PivotTrajectory tr = SimulatePivot(p, 60.0 * kDeg, 0.0, 5.0, 1e-3);
  ASSERT_FALSE(tr.stop_times.empty());
  EXPECT_TRUE(tr.sticking.back());
  const PivotState end = tr.Final();
  EXPECT_EQ(end.omega, 0.0);
  // at rest, the pads hold gravity
  EXPECT_LE(std::abs(PivotGravityTorque(p, end.theta)), 2.0 * p.torsional_limit_per_contact * (1 + 1e-12));
  // once sticking it never slips again; only a handful of events (no chattering)
  bool stuck = false;
  for (std::size_t k = 0; k < tr.times.size(); ++k) {
    if (stuck) {
      ASSERT_TRUE(tr.sticking[k]);
    }
    stuck = stuck || (k > 0 && tr.sticking[k]);
  }
  EXPECT_LE(tr.stop_times.size(), 3u);
}

TEST(PivotModelTest, TimeToNinetyDegreesFallsAsTheTorsionalLimitFalls) {
  PivotParameters p = SmallObject();
  const double theta0 = 10.0 * kDeg;
  const double critical = CriticalTorsionalLimit(p, theta0);
  double previous = std::numeric_limits<double>::infinity();
  for (double fraction : {0.99, 0.9, 0.75, 0.5, 0.25, 0.1, 0.0}) {
    p.torsional_limit_per_contact = fraction * critical;
    const double t90 = SimulatePivot(p, theta0, 0.0, 10.0, 1e-3).TimeToReach(90.0 * kDeg);
    ASSERT_TRUE(std::isfinite(t90)) << fraction;
    EXPECT_LT(t90, previous) << fraction;
    previous = t90;
  }
}

TEST(PivotModelTest, HandCheckedCoulombSwing) {
  // m g d = 0.1 * 9.81 * 0.05 = 0.04905 N m; two pads of 0.01 N m; start at 30 deg from rest.
  // work-energy for a one-way slip: 1/2 I w^2 = m g d (cos th0 - cos th) - 0.02 (th - th0).
  // at 90 deg: 0.04905 * 0.8660254 - 0.02 * pi / 3 = 0.0215334 J -> w = sqrt(2 * 0.0215334 / 3.5e-4)
  // = 11.0935 rad/s. the start acceleration is (0.04905 * 0.5 - 0.02) / 3.5e-4 = 12.9286 rad/s^2.
  PivotParameters p = SmallObject();
  p.torsional_limit_per_contact = 0.01;
  const double theta0 = 30.0 * kDeg;
  const PivotTrajectory tr = SimulatePivot(p, theta0, 0.0, 0.4, 1e-4);

  // early motion is a constant-acceleration parabola
  const double alpha0 = (0.04905 * 0.5 - 0.02) / 3.5e-4;
  EXPECT_NEAR(alpha0, 12.9286, 1e-4);
  EXPECT_NEAR(tr.theta[10] - theta0, 0.5 * alpha0 * 1e-3 * 1e-3, 1e-9);

  const double t90 = tr.TimeToReach(90.0 * kDeg);
  ASSERT_TRUE(std::isfinite(t90));
  // omega at t90, from the samples around it (linear is plenty at dt = 0.1 ms)
  const std::size_t k = static_cast<std::size_t>(t90 / 1e-4);
  const double w90 = tr.omega[k] + (tr.omega[k + 1] - tr.omega[k]) * (t90 - tr.times[k]) / 1e-4;
  EXPECT_NEAR(w90, 11.0935, 2e-3);

  // the work-energy identity holds at every sample while the slip is one-way
  for (std::size_t i = 0; i < tr.times.size() && tr.omega[i] >= 0.0; ++i) {
    const double lhs = 0.5 * p.inertia_about_axis * tr.omega[i] * tr.omega[i];
    const double rhs = 0.04905 * (std::cos(theta0) - std::cos(tr.theta[i])) - 0.02 * (tr.theta[i] - theta0);
    ASSERT_NEAR(lhs, rhs, 1e-10) << tr.times[i];
  }
}

TEST(PivotModelTest, ViscousDampingSlowsTheSlip) {
  PivotParameters p = SmallObject();
  const double free_t90 = SimulatePivot(p, 10.0 * kDeg, 0.0, 5.0, 1e-3).TimeToReach(90.0 * kDeg);
  p.viscous = 1e-3;
  const double damped_t90 = SimulatePivot(p, 10.0 * kDeg, 0.0, 5.0, 1e-3).TimeToReach(90.0 * kDeg);
  EXPECT_GT(damped_t90, free_t90);
}

TEST(PivotModelTest, StartsMovingWithAnInitialVelocityEvenWhenStickingWouldHold) {
  PivotParameters p = SmallObject();
  p.torsional_limit_per_contact = CriticalTorsionalLimit(p, kPi / 2.0);  // holds anywhere at rest
  const PivotTrajectory tr = SimulatePivot(p, 10.0 * kDeg, 1.0, 1.0, 1e-3);
  EXPECT_FALSE(tr.sticking[0]);
  EXPECT_GT(tr.theta[5], 10.0 * kDeg);
  EXPECT_TRUE(tr.sticking.back());  // friction stops it and then it holds
  EXPECT_EQ(tr.stop_times.size(), 1u);
}

TEST(PivotModelTest, TimeToReachInterpolatesAndReportsNever) {
  PivotTrajectory tr;
  tr.times = {0.0, 1.0};
  tr.theta = {0.0, 1.0};
  tr.omega = {1.0, 1.0};  // a straight line: hermite is exact
  tr.sticking = {false, false};
  EXPECT_NEAR(tr.TimeToReach(0.25), 0.25, 1e-12);
  EXPECT_EQ(tr.TimeToReach(0.0), 0.0);
  EXPECT_TRUE(std::isnan(tr.TimeToReach(2.0)));
  EXPECT_TRUE(std::isnan(PivotTrajectory{}.TimeToReach(0.0)));
}

TEST(PivotModelTest, RejectsNonPhysicalParameters) {
  PivotParameters p = SmallObject();
  EXPECT_THROW(SimulatePivot(PivotParameters{}, 0.1, 0.0, 1.0, 1e-3), std::invalid_argument);  // unset
  EXPECT_THROW(SimulatePivot(p, 0.1, 0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(SimulatePivot(p, 0.1, 0.0, -1.0, 1e-3), std::invalid_argument);
  p.inertia_about_axis = 0.5 * p.mass * p.com_distance * p.com_distance;  // below the parallel-axis term
  EXPECT_THROW(SimulatePivot(p, 0.1, 0.0, 1.0, 1e-3), std::invalid_argument);
  p = SmallObject();
  p.torsional_limit_per_contact = -1.0;
  EXPECT_THROW(SimulatePivot(p, 0.1, 0.0, 1.0, 1e-3), std::invalid_argument);
}

// Training B-like object (99 g, COM 55 mm off the axis) on two rubber pads at 1 N each
PivotParameters PaddedObject(double normal_force) {
  PivotParameters p;
  p.mass = 0.099;
  p.com_distance = 0.055;
  p.inertia_about_axis = 5.164e-4;
  p.contacts = 2;
  PivotPadContact pad;
  pad.static_friction = 0.7;
  pad.normal_force = normal_force;
  pad.patch_mean_radius = 0.0052;
  p.pad = pad;
  return p;
}

// the static hold of both pads at rest: 2 mu N r sqrt(1 - (m g / 2 mu N)^2)
double StaticHold(const PivotParameters& p) {
  const PivotPadContact& pad = *p.pad;
  const double used = p.mass * p.gravity / 2.0 / (pad.static_friction * pad.normal_force);
  return 2.0 * pad.static_friction * pad.normal_force * pad.patch_mean_radius * std::sqrt(1.0 - used * used);
}

TEST(PivotModelTest, PadLawHoldsBelowItsStaticLimitUnderTheWeightAndSlipsAbove) {
  const PivotParameters p = PaddedObject(1.5);
  const double critical = std::asin(StaticHold(p) / (p.mass * p.gravity * p.com_distance));  // [rad]
  ASSERT_GT(critical, 5.0 * kDeg);
  const PivotTrajectory hold = SimulatePivot(p, 0.98 * critical, 0.0, 1.0, 1e-3);
  EXPECT_EQ(hold.Final().theta, 0.98 * critical);
  EXPECT_TRUE(hold.sticking.back());
  const PivotTrajectory slip = SimulatePivot(p, 1.02 * critical, 0.0, 1.0, 1e-3);
  EXPECT_GT(slip.Final().theta, 1.02 * critical + 5.0 * kDeg);  // breakaway: the kinetic part is far lower
}

TEST(PivotModelTest, PadLawWithoutRateOrBreakawayOrCouplingIsCoulomb) {
  PivotParameters pad = PaddedObject(1.0);
  pad.pad->rubber.kinetic_ratio = 1.0;
  pad.pad->rubber.rate_strengthening = 0.0;
  pad.pad->limit_surface = false;
  PivotParameters coulomb = pad;
  coulomb.pad.reset();
  coulomb.torsional_limit_per_contact = 0.7 * 1.0 * 0.0052;
  const PivotTrajectory a = SimulatePivot(pad, 20.0 * kDeg, 0.0, 2.0, 1e-3);
  const PivotTrajectory b = SimulatePivot(coulomb, 20.0 * kDeg, 0.0, 2.0, 1e-3);
  ASSERT_EQ(a.theta.size(), b.theta.size());
  for (std::size_t k = 0; k < a.theta.size(); ++k) EXPECT_NEAR(a.theta[k], b.theta[k], 1e-12);
}

TEST(PivotModelTest, PadLawDissipatesAndItsRateAndCouplingActTheRightWay) {
  // Training B's grid-searched grip (3.5 N), breaking away just past its static limit
  const PivotParameters p = PaddedObject(3.5);
  const double start = 1.05 * std::asin(StaticHold(p) / (p.mass * p.gravity * p.com_distance));  // [rad]
  const PivotTrajectory tr = SimulatePivot(p, start, 0.0, 8.0, 1e-3);
  // friction only takes energy out while slipping
  for (std::size_t k = 1; k < tr.times.size(); ++k)
    EXPECT_LE(Energy(p, tr.theta[k], tr.omega[k]), Energy(p, tr.theta[k - 1], tr.omega[k - 1]) + 1e-12) << k;
  const double t90 = tr.TimeToReach(kPi / 2.0);
  ASSERT_TRUE(std::isfinite(t90));
  // stronger rate dependence: slower; no coupling: the pads keep more torsion, also slower
  PivotParameters stiffer = p;
  stiffer.pad->rubber.rate_strengthening *= 2.0;
  EXPECT_GT(SimulatePivot(stiffer, start, 0.0, 8.0, 1e-3).TimeToReach(kPi / 2.0), 1.5 * t90);
  // (from 60 deg, where both break away at once)
  PivotParameters uncoupled = p;
  uncoupled.pad->limit_surface = false;
  EXPECT_GT(SimulatePivot(uncoupled, 60.0 * kDeg, 0.0, 8.0, 1e-3).TimeToReach(kPi / 2.0),
            SimulatePivot(p, 60.0 * kDeg, 0.0, 8.0, 1e-3).TimeToReach(kPi / 2.0));
  // no free fall: under 150 deg/s anywhere between 30 and 170 deg
  for (std::size_t k = 0; k < tr.times.size(); ++k) {
    if (tr.theta[k] > 30.0 * kDeg && tr.theta[k] < 170.0 * kDeg) {
      EXPECT_LT(tr.omega[k], 150.0 * kDeg) << tr.times[k];
    }
  }
}

TEST(PivotModelTest, RejectsAPadLawNextToAFixedLimit) {
  PivotParameters p = PaddedObject(1.0);
  p.torsional_limit_per_contact = 0.001;
  EXPECT_THROW(SimulatePivot(p, 0.1, 0.0, 1.0, 1e-3), std::invalid_argument);
  p = PaddedObject(1.0);
  p.pad->normal_force = 0.0;
  EXPECT_THROW(SimulatePivot(p, 0.1, 0.0, 1.0, 1e-3), std::invalid_argument);
  p = PaddedObject(1.0);
  p.pad->rubber.reference_speed = -1.0;
  EXPECT_THROW(SimulatePivot(p, 0.1, 0.0, 1.0, 1e-3), std::invalid_argument);
}

TEST(PivotModelTest, PatchFormulas) {
  // mu 0.5, N 10 N, a 5 mm
  EXPECT_NEAR(TorsionalLimitUniformDisc(0.5, 10.0, 0.005), 2.0 / 3.0 * 0.025, 1e-15);
  EXPECT_NEAR(TorsionalLimitHertz(0.5, 10.0, 0.005), 0.5890486 * 0.025, 1e-9);
  EXPECT_NEAR(RectangleMeanRadius(0.022, 0.020), 0.00804, 5e-6);
  EXPECT_NEAR(RectangleMeanRadius(0.022, 0.0375), 0.0116, 5e-5);
  EXPECT_NEAR(RectangleMeanRadius(0.020, 0.020), 0.00765, 5e-6);
  EXPECT_NEAR(RectangleMeanRadius(0.020, 0.022), RectangleMeanRadius(0.022, 0.020), 1e-15);
  EXPECT_NEAR(TorsionalLimitUniformRectangle(0.5, 10.0, 0.022, 0.020), 5.0 * RectangleMeanRadius(0.022, 0.020),
              1e-15);
  // the section 3 example: m g d 0.049 N m, mu 0.5, 22 x 20 mm, two pads -> N_crit about 6.1 N
  EXPECT_NEAR(0.049 / (2.0 * TorsionalLimitUniformRectangle(0.5, 1.0, 0.022, 0.020)), 6.1, 0.05);
}

TEST(PivotModelTest, RectangleMeanRadiusMatchesNumericalIntegration) {
  for (const auto& [w, l] : {std::pair{0.022, 0.020}, std::pair{0.022, 0.0375}, std::pair{0.005, 0.040}}) {
    // midpoint rule on a 400 x 400 grid
    const int n = 400;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double x = (i + 0.5) / n * w - 0.5 * w;
        const double y = (j + 0.5) / n * l - 0.5 * l;
        sum += std::hypot(x, y);
      }
    }
    EXPECT_NEAR(RectangleMeanRadius(w, l), sum / (n * n), 1e-7) << w << " x " << l;
  }
  EXPECT_NEAR(RectangleMeanRadius(0.0, 0.04), 0.01, 1e-15);  // a segment
}

TEST(PivotModelTest, IsDeterministic) {
  PivotParameters p = SmallObject();
  p.torsional_limit_per_contact = 0.005;
  p.viscous = 2e-4;
  const PivotTrajectory a = SimulatePivot(p, 15.0 * kDeg, 0.0, 4.0, 1e-3);
  const PivotTrajectory b = SimulatePivot(p, 15.0 * kDeg, 0.0, 4.0, 1e-3);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.stop_times, b.stop_times);
}

}  // namespace
}  // namespace slip

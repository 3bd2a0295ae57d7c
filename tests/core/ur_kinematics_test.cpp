#include "engine/core/ur_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>

namespace slip {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPositionTolerance = 1e-9;  // [m]
constexpr double kRotationTolerance = 1e-9;  // [rad]
constexpr double kJointTolerance = 1e-7;     // [rad]

// T = Rz(theta) Tz(d) Tx(a) Rx(alpha), composed from elementary transforms (not the multiplied-out
// matrix the implementation uses)
Eigen::Isometry3d DhProductTerm(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0.0, 0.0, d));
  T.translate(Eigen::Vector3d(a, 0.0, 0.0));
  T.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return T;
}

JointVector RandomJoints(std::mt19937* rng, double range) {
  std::uniform_real_distribution<double> uniform(-range, range);
  JointVector q;
  for (int j = 0; j < 6; ++j) q(j) = uniform(*rng);
  return q;
}

// angle between two rotations [rad]
double RotationError(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  return Eigen::AngleAxisd(X_a.linear().transpose() * X_b.linear()).angle();
}

double PositionError(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  return (X_a.translation() - X_b.translation()).norm();
}

// largest joint difference modulo 2 pi [rad]
double JointErrorModulo(const JointVector& q_a, const JointVector& q_b) {
  double worst = 0.0;
  for (int j = 0; j < 6; ++j) worst = std::fmax(worst, std::abs(std::remainder(q_a(j) - q_b(j), 2 * kPi)));
  return worst;
}

bool IsWrapped(const JointVector& q) {
  for (int j = 0; j < 6; ++j) {
    if (!(q(j) > -kPi && q(j) <= kPi)) return false;
  }
  return true;
}

TEST(UrKinematicsTest, Ur5DhParametersMatchSpec) {
  const DhParameters dh = Ur5DhParameters();
  const std::array<double, 6> d = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  const std::array<double, 6> a = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  const std::array<double, 6> alpha = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(dh.d[i], d[i]) << "d" << i + 1;
    EXPECT_DOUBLE_EQ(dh.a[i], a[i]) << "a" << i + 1;
    EXPECT_DOUBLE_EQ(dh.alpha[i], alpha[i]) << "alpha" << i + 1;
  }
  EXPECT_DOUBLE_EQ(UrKinematics().dh().a[2], -0.39225);
}

TEST(UrKinematicsTest, ForwardDhMatchesDhProduct) {
  const UrKinematics kinematics;
  const DhParameters dh = Ur5DhParameters();
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = RandomJoints(&rng, 2 * kPi);

    // independent chain product
    Eigen::Isometry3d X_0i = Eigen::Isometry3d::Identity();
    const std::array<Eigen::Isometry3d, 6> frames = kinematics.ForwardDhFrames(q);
    for (int i = 0; i < 6; ++i) {
      X_0i = X_0i * DhProductTerm(q(i), dh.d[i], dh.a[i], dh.alpha[i]);
      EXPECT_LT((frames[i].matrix() - X_0i.matrix()).cwiseAbs().maxCoeff(), 1e-12)
          << "frame " << i + 1 << " trial " << trial;
    }
    EXPECT_LT((kinematics.ForwardDh(q).matrix() - X_0i.matrix()).cwiseAbs().maxCoeff(), 1e-12)
        << "trial " << trial;

    // base_link = Rz(pi) of DH frame 0: x and y flip, z stays
    const Eigen::Isometry3d X_bt = kinematics.Forward(q);
    const Eigen::Matrix3d flip = Eigen::Vector3d(-1, -1, 1).asDiagonal();
    EXPECT_LT((X_bt.linear() - flip * X_0i.linear()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((X_bt.translation() - flip * X_0i.translation()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(UrKinematicsTest, ZeroPoseMatchesHandDerivation) {
  // q = 0: x1 = x0, z1 = -y0; a2, a3 run along x0; d4 along -y0; frame 4 has z4 = -z0 so d5 goes down;
  // z5 = -y0 so d6 goes along -y0. flange (a2 + a3, -(d4 + d6), d1 - d5) = (-0.81725, -0.19145, -0.005491),
  // rotation Rx(pi/2)
  const UrKinematics kinematics;
  const Eigen::Isometry3d X_06 = kinematics.ForwardDh(JointVector::Zero());
  EXPECT_NEAR(X_06.translation().x(), -0.81725, 1e-12);
  EXPECT_NEAR(X_06.translation().y(), -0.19145, 1e-12);
  EXPECT_NEAR(X_06.translation().z(), -0.005491, 1e-12);
  Eigen::Matrix3d R_06;
  R_06 << 1, 0, 0,
          0, 0, -1,
          0, 1, 0;
  EXPECT_LT((X_06.linear() - R_06).cwiseAbs().maxCoeff(), 1e-12);

  // base_link: x and y flip
  const Eigen::Isometry3d X_bt = kinematics.Forward(JointVector::Zero());
  EXPECT_NEAR(X_bt.translation().x(), 0.81725, 1e-12);
  EXPECT_NEAR(X_bt.translation().y(), 0.19145, 1e-12);
  EXPECT_NEAR(X_bt.translation().z(), -0.005491, 1e-12);
  Eigen::Matrix3d R_bt;
  R_bt << -1, 0, 0,
          0, 0, 1,
          0, 1, 0;
  EXPECT_LT((X_bt.linear() - R_bt).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(UrKinematicsTest, UprightPoseMatchesHandDerivation) {
  // q = (0, -pi/2, 0, -pi/2, 0, 0): upper arm and forearm point up, flange at height
  // d1 - a2 - a3 + d5 = 1.001059 m, offset -(d4 + d6) = -0.19145 m along y0; x6 = -x0, y6 = -z0, z6 = -y0
  const UrKinematics kinematics;
  JointVector q;
  q << 0, -kPi / 2, 0, -kPi / 2, 0, 0;
  const Eigen::Isometry3d X_06 = kinematics.ForwardDh(q);
  EXPECT_NEAR(X_06.translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(X_06.translation().y(), -0.19145, 1e-12);
  EXPECT_NEAR(X_06.translation().z(), 1.001059, 1e-12);
  Eigen::Matrix3d R_06;
  R_06 << -1, 0, 0,
          0, 0, -1,
          0, -1, 0;
  EXPECT_LT((X_06.linear() - R_06).cwiseAbs().maxCoeff(), 1e-12);

  const Eigen::Isometry3d X_bt = kinematics.Forward(q);
  EXPECT_NEAR(X_bt.translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(X_bt.translation().y(), 0.19145, 1e-12);
  EXPECT_NEAR(X_bt.translation().z(), 1.001059, 1e-12);
}

// every solution reproduces X and one of them is q_seed modulo 2 pi; returns the solution count
int CheckRoundTrip(const UrKinematics& kinematics, const JointVector& q_seed, const std::string& label) {
  const Eigen::Isometry3d X = kinematics.Forward(q_seed);
  const std::vector<JointVector> solutions = kinematics.Inverse(X, q_seed(5));
  EXPECT_LE(solutions.size(), 8u) << label;
  double closest = 1e300;
  for (const JointVector& q : solutions) {
    const Eigen::Isometry3d X_q = kinematics.Forward(q);
    EXPECT_LT(PositionError(X_q, X), kPositionTolerance) << label << " q " << q.transpose();
    EXPECT_LT(RotationError(X_q, X), kRotationTolerance) << label << " q " << q.transpose();
    EXPECT_TRUE(IsWrapped(q)) << label << " q " << q.transpose();
    closest = std::fmin(closest, JointErrorModulo(q, q_seed));
  }
  EXPECT_LT(closest, kJointTolerance) << label << " seed " << q_seed.transpose();
  return static_cast<int>(solutions.size());
}

TEST(UrKinematicsTest, InverseRoundTripOnRandomPoses) {
  const UrKinematics kinematics;
  std::mt19937 rng(7);
  std::map<int, int> histogram;  // solution count -> poses
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q = RandomJoints(&rng, 2 * kPi);
    ++histogram[CheckRoundTrip(kinematics, q, "trial " + std::to_string(trial))];
  }
  std::cout << "[ info     ] solutions per pose (count: poses):";
  int most_common = 0;
  int most_poses = 0;
  for (const auto& [count, poses] : histogram) {
    std::cout << " " << count << ": " << poses;
    if (poses > most_poses) {
      most_common = count;
      most_poses = poses;
    }
  }
  std::cout << "\n";
  EXPECT_EQ(most_common, 8);
  EXPECT_EQ(histogram.count(0), 0u);
}

TEST(UrKinematicsTest, InverseDhRoundTrip) {
  const UrKinematics kinematics;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q_seed = RandomJoints(&rng, kPi);
    const Eigen::Isometry3d X_06 = kinematics.ForwardDh(q_seed);
    const std::vector<JointVector> solutions = kinematics.InverseDh(X_06);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    double closest = 1e300;
    for (const JointVector& q : solutions) {
      EXPECT_LT(PositionError(kinematics.ForwardDh(q), X_06), kPositionTolerance);
      EXPECT_LT(RotationError(kinematics.ForwardDh(q), X_06), kRotationTolerance);
      closest = std::fmin(closest, JointErrorModulo(q, q_seed));
    }
    EXPECT_LT(closest, kJointTolerance) << "trial " << trial;
  }
}

TEST(UrKinematicsTest, StretchedElbowAndNearSingularWrist) {
  const UrKinematics kinematics;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q = RandomJoints(&rng, kPi);
    q(2) = 0.0;  // elbow stretched: the two elbow branches meet
    CheckRoundTrip(kinematics, q, "stretched " + std::to_string(trial));
    q = RandomJoints(&rng, kPi);
    q(4) = trial % 2 == 0 ? 1e-6 : -1e-6;  // close to, not at, the wrist singularity: q6 still recovered
    CheckRoundTrip(kinematics, q, "near singular " + std::to_string(trial));
  }
}

// the singular-branch solutions (|sin q5| tiny) of Inverse(X, hint)
std::vector<JointVector> SingularSolutions(const UrKinematics& kinematics, const Eigen::Isometry3d& X,
                                           double hint) {
  std::vector<JointVector> singular;
  for (const JointVector& q : kinematics.Inverse(X, hint)) {
    if (std::abs(std::sin(q(4))) < 1e-9) singular.push_back(q);
  }
  return singular;
}

TEST(UrKinematicsTest, SingularWristTakesHint) {
  // at q5 = 0 or pi the axes of joints 2, 3, 4 and 6 are all parallel: a one-parameter family of
  // solutions, from which q6 = hint picks one, or the reachable q6 nearest the hint
  const UrKinematics kinematics;
  std::mt19937 rng(5);
  const double hint = 0.7;  // [rad]
  int honoured = 0;
  int clamped = 0;
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q_seed = RandomJoints(&rng, kPi);
    q_seed(4) = trial % 2 == 0 ? 0.0 : kPi;
    const Eigen::Isometry3d X = kinematics.Forward(q_seed);
    const std::string label = "trial " + std::to_string(trial);
    for (const JointVector& q : kinematics.Inverse(X, hint)) {
      EXPECT_LT(PositionError(kinematics.Forward(q), X), kPositionTolerance) << label;
      EXPECT_LT(RotationError(kinematics.Forward(q), X), kRotationTolerance) << label;
    }

    // one wrist solution per elbow branch on the singular shoulder branch, not two
    const std::vector<JointVector> singular = SingularSolutions(kinematics, X, hint);
    ASSERT_GE(singular.size(), 1u) << label;
    ASSERT_LE(singular.size(), 2u) << label;
    EXPECT_LE(kinematics.Inverse(X, hint).size(), 6u) << label;
    const double q6 = singular[0](5);
    if (std::abs(q6 - hint) < 1e-12) {
      ++honoured;
    } else {
      // the hint is out of the elbow's reach: the elbow is at its limit and no reachable q6 on a 0.1 deg
      // grid lies nearer to the hint
      ++clamped;
      for (const JointVector& q : singular) EXPECT_LT(std::abs(std::sin(q(2))), 1e-6) << label;
      const double chosen = std::abs(std::remainder(q6 - hint, 2 * kPi));
      double nearest = 1e300;
      for (int k = 0; k < 3600; ++k) {
        const double q6_grid = -kPi + (k + 0.5) * 2 * kPi / 3600;
        const std::vector<JointVector> at_grid = SingularSolutions(kinematics, X, q6_grid);
        if (!at_grid.empty() && std::abs(at_grid[0](5) - q6_grid) < 1e-12) {
          nearest = std::fmin(nearest, std::abs(std::remainder(q6_grid - hint, 2 * kPi)));
        }
      }
      EXPECT_LE(chosen, nearest + 1e-9) << label;
      EXPECT_GT(chosen, nearest - 2 * kPi / 3600) << label;
    }

    // with the seed's own q6 as hint the seed is among the solutions
    CheckRoundTrip(kinematics, q_seed, "singular " + label);
  }
  std::cout << "[ info     ] singular wrist: hint kept " << honoured << ", clamped " << clamped << "\n";
  EXPECT_GT(honoured, 0);
  EXPECT_GT(clamped, 0);
}

TEST(UrKinematicsTest, UnreachablePoseGivesNoSolution) {
  const UrKinematics kinematics;

  // 2 m from the base, beyond the 0.85 m reach
  Eigen::Isometry3d X_far = Eigen::Isometry3d::Identity();
  X_far.translation() << 2.0, 0.0, 0.3;
  EXPECT_TRUE(kinematics.Inverse(X_far).empty());
  EXPECT_FALSE(kinematics.InverseNearest(X_far, JointVector::Zero()).has_value());

  // wrist 2 origin on the base axis: inside the shoulder cylinder of radius d4
  Eigen::Isometry3d X_inside = Eigen::Isometry3d::Identity();
  X_inside.translation() << 0.0, 0.0, 0.3 + 0.0823;  // z6 = z, so p05 = (0, 0, 0.3)
  EXPECT_TRUE(kinematics.Inverse(X_inside).empty());
}

TEST(UrKinematicsTest, InverseNearestReturnsSeed) {
  const UrKinematics kinematics;
  std::mt19937 rng(13);
  std::normal_distribution<double> noise(0.0, 0.01);  // [rad]
  for (int trial = 0; trial < 200; ++trial) {
    // seed outside (-pi, pi]: the result must come back shifted to the seed, not wrapped
    const JointVector q_seed = RandomJoints(&rng, 2 * kPi);
    const Eigen::Isometry3d X = kinematics.Forward(q_seed);
    const std::optional<JointVector> q = kinematics.InverseNearest(X, q_seed);
    ASSERT_TRUE(q.has_value()) << "trial " << trial;
    EXPECT_LT((*q - q_seed).cwiseAbs().maxCoeff(), kJointTolerance) << "trial " << trial;

    // a nearby reference picks the same solution, away from where elbow or wrist branches meet
    // (there the other branch may well be nearer to a perturbed reference)
    if (std::abs(std::sin(q_seed(2))) < 0.1 || std::abs(std::sin(q_seed(4))) < 0.1) continue;
    JointVector q_ref = q_seed;
    for (int j = 0; j < 6; ++j) q_ref(j) += noise(rng);
    const std::optional<JointVector> q_near = kinematics.InverseNearest(X, q_ref);
    ASSERT_TRUE(q_near.has_value()) << "trial " << trial;
    EXPECT_LT((*q_near - q_seed).cwiseAbs().maxCoeff(), kJointTolerance) << "trial " << trial;
  }
}

TEST(UrKinematicsTest, OtherDhParametersRoundTrip) {
  // UR10 (CB3) parameters: the inverse is not tied to the UR5 numbers
  DhParameters ur10 = Ur5DhParameters();
  ur10.d = {0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922};
  ur10.a = {0.0, -0.612, -0.5723, 0.0, 0.0, 0.0};
  const UrKinematics kinematics(ur10);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 100; ++trial) {
    CheckRoundTrip(kinematics, RandomJoints(&rng, 2 * kPi), "ur10 trial " + std::to_string(trial));
  }
}

}  // namespace
}  // namespace slip

// The world's contact solver on multibody contacts: a real rolling friction still holds a ball on
// a slope (its rows stay), and without one the ball rolls on a multibody table as it does on the
// static ground, whose rigid-rigid contact keeps Bullet's own rows (the placeholder rolling
// friction adds no resistance on either). Its warm start rests a ball where the cold start does in a
// fraction of the sweeps, and its sweep count follows the residual and the cap.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/sim/urdf_loader.h"
#include "engine/sim/world.h"
#include "tests/support/inline_urdf.h"

namespace slip {
namespace {

constexpr double kRadius = 0.02;   // [m]
constexpr double kSlope = 0.05;    // tan of the slope [-]
constexpr double kTopZ = 0.01;     // the table's top surface [m]

// a fixed-base multibody whose one link (on a servo-held slide) is the table top, so the ball's
// contact is a multibody contact
int AddTable(World& world) {
  const std::string xml =
      "<robot name=\"table\"><link name=\"base\"/>"
      "<joint name=\"lift\" type=\"prismatic\"><parent link=\"base\"/><child link=\"top\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-0.01\" upper=\"0.01\" effort=\"1000\" velocity=\"1\"/></joint>"
      "<link name=\"top\">" + testing::Inertial(5.0, "0 0 0", 0.1, 0.1, 0.1) +
      "<collision><geometry><box size=\"1.0 0.4 0.02\"/></geometry></collision></link></robot>";
  const int id = world.AddModel(LoadUrdfString(xml, "table.urdf"), Eigen::Isometry3d::Identity());
  JointServoCommand hold;
  hold.position = 0.0;
  hold.max_effort = 1000.0;
  world.SetJointServo(id, 0, hold);
  return id;
}

// the ball's travel along the slope after `seconds`, on the multibody table or on the ground [m]
double BallTravel(double rolling_friction, double seconds, bool on_table) {
  WorldConfig config;
  const double g = 9.81, a = std::atan(kSlope);
  config.gravity = Eigen::Vector3d(g * std::sin(a), 0.0, -g * std::cos(a));  // the slope, tilted into gravity
  World world(config);
  if (on_table) AddTable(world);
  else world.AddGroundPlane(kTopZ);
  auto ball = std::make_shared<RobotModel>(*LoadUrdfString(testing::SphereUrdf(0.1, kRadius), "ball.urdf"));
  ball->links[ball->root].material.rolling_friction = rolling_friction;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.0, kTopZ + kRadius);
  const int id = world.AddModel(ball, X);
  const double x0 = world.LinkPose(id, 0).translation().x();
  const int steps = static_cast<int>(std::lround(seconds / config.dt));
  for (int i = 0; i < steps; ++i) EXPECT_EQ(world.Step(), StepStatus::kOk);
  return world.LinkPose(id, 0).translation().x() - x0;
}

TEST(MultibodyContactSolverTest, RealRollingFrictionHoldsTheBallOnTheSlope) {
  // combined rolling length r mu_table = 0.004 x 0.5 = 2 mm: it holds while tan(slope) < 2 mm / R = 0.1
  EXPECT_LT(std::abs(BallTravel(0.004, 0.5, true)), 1e-3);
  EXPECT_LT(std::abs(BallTravel(0.004, 0.5, false)), 1e-3);
}

TEST(MultibodyContactSolverTest, WithoutRollingFrictionTheBallRollsOnTheTableAsOnTheGround) {
  const double on_ground = BallTravel(0.0, 0.5, false);
  EXPECT_GT(on_ground, 0.03);  // it rolls: about 4 to 6 cm in 0.5 s down a 5 % slope
  EXPECT_NEAR(BallTravel(0.0, 0.5, true), on_ground, 0.01 * on_ground);
}

}  // namespace
}  // namespace slip

namespace slip {
namespace {

struct RestingBall {
  int64_t sweeps = 0;        // the solver's, all 100 steps
  Eigen::Vector3d position;  // the ball's at the end [m]
};

// the ball dropped from 1 mm onto the multibody table, then resting, for 100 steps
RestingBall RestOnTable(double residual_threshold, int iterations, double warm_start) {
  WorldConfig config;
  config.solver_iterations = iterations;
  config.residual_threshold = residual_threshold;
  config.multibody_warm_start = warm_start;
  World world(config);
  AddTable(world);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.0, 0.0, kTopZ + kRadius + 1e-3);
  const int ball = world.AddModel(LoadUrdfString(testing::SphereUrdf(0.1, kRadius), "ball.urdf"), X);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(world.Step(), StepStatus::kOk);
  return {world.solver_sweeps(), world.LinkPose(ball, 0).translation()};
}

int64_t RestingBallSweeps(double residual_threshold, int iterations) {
  return RestOnTable(residual_threshold, iterations, 0.0).sweeps;
}

TEST(MultibodyContactSolverTest, AWarmStartRestsTheBallWhereTheColdStartDoesInAFractionOfTheSweeps) {
  const RestingBall cold = RestOnTable(1e-16, 100, 0.0);
  const RestingBall warm = RestOnTable(1e-16, 100, 1.0);
  // every solver call sweeps once at least: count the sweeps beyond that
  const int64_t calls = RestOnTable(1e-16, 1, 0.0).sweeps;
  EXPECT_LT((warm.sweeps - calls) * 3, cold.sweeps - calls) << "warm " << warm.sweeps << ", cold " << cold.sweeps;
  EXPECT_LT((warm.position - cold.position).norm(), 1e-8) << (warm.position - cold.position).transpose();
  EXPECT_NEAR(warm.position.z(), kTopZ + kRadius, 2e-4);  // on the table, within the collision margin
}

TEST(MultibodyContactSolverTest, CountsItsSweepsWhichATighterResidualRaisesUpToTheCap) {
  // a cap of one sweep counts the solver's calls: every call sweeps at least once
  const int64_t calls = RestingBallSweeps(1e-16, 1);
  EXPECT_GE(calls, 100);
  const int64_t loose = RestingBallSweeps(1e-4, 30);
  const int64_t tight = RestingBallSweeps(1e-16, 30);
  EXPECT_GE(loose, calls);
  EXPECT_GT(tight, loose);
  EXPECT_LE(tight, 30 * calls);
  const int64_t capped = RestingBallSweeps(1e-16, 3);
  EXPECT_LE(capped, 3 * calls);
  EXPECT_LT(capped, tight);
}

}  // namespace
}  // namespace slip

// Analytic checks of the world: free fall, a compound pendulum, determinism, blow-up handling.

#include "engine/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/core/config_error.h"
#include "engine/sim/urdf_loader.h"
#include "tests/support/inline_urdf.h"

namespace slip {
namespace {

using testing::Inertial;
using testing::Num;

TEST(WorldTest, FreeFallFollowsTheIntegratorAndTheAnalyticParabola) {
  WorldConfig config;
  World world(config);
  const auto ball = LoadUrdfString(testing::SphereUrdf(0.2, 0.02), "ball.urdf");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double z0 = 10.0;
  X.translation() = Eigen::Vector3d(0, 0, z0);
  const int id = world.AddModel(ball, X);
  const double g = 9.81, dt = config.dt;
  for (int n = 1; n <= 1000; ++n) {
    ASSERT_EQ(world.Step(), StepStatus::kOk);
    const double z = world.LinkPose(id, 0).translation().z();
    // semi-implicit Euler: z_n = z0 - g dt^2 n (n + 1) / 2, exactly
    EXPECT_NEAR(z, z0 - g * dt * dt * n * (n + 1) / 2.0, 1e-9) << "step " << n;
    // and within the integrator's O(dt) bound of the parabola z0 - g t^2 / 2
    const double t = n * dt;
    EXPECT_NEAR(z, z0 - 0.5 * g * t * t, 0.5 * g * dt * t + 1e-9);
  }
  EXPECT_NEAR(world.LinkComLinearVelocity(id, 0).z(), -g * 1.0, 1e-9);
}

// a link swinging about a horizontal axis; COM at distance d below the axis
std::string PendulumUrdf(double mass, double d, double icom, const std::string& inertial_rpy,
                         const std::string& axis) {
  return "<robot name=\"pendulum\"><link name=\"base\"/>"
         "<joint name=\"hinge\" type=\"continuous\"><parent link=\"base\"/><child link=\"bob\"/>"
         "<origin xyz=\"0 0 1\"/><axis xyz=\"" + axis + "\"/></joint>"
         "<link name=\"bob\">" + Inertial(mass, "0 0 " + Num(-d), icom, icom * 1.5, icom * 0.5, inertial_rpy) +
         "</link></robot>";
}

// period from upward zero crossings of the joint angle [s]
double MeasurePeriod(World& world, int id, int steps) {
  double last = world.JointPositions(id)[0];
  std::vector<double> crossings;
  for (int i = 0; i < steps; ++i) {
    world.Step();
    const double q = world.JointPositions(id)[0];
    if (last < 0.0 && q >= 0.0) crossings.push_back(world.time() - world.config().dt * q / (q - last));
    last = q;
  }
  if (crossings.size() < 2) return 0.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(WorldTest, PendulumPeriodMatchesTheCompoundPendulumFormula) {
  const double m = 0.8, d = 0.25, icom = 0.004, g = 9.81;
  WorldConfig config;
  World world(config);
  const int id = world.AddModel(LoadUrdfString(PendulumUrdf(m, d, icom, "0 0 0", "1 0 0"), "p.urdf"),
                                Eigen::Isometry3d::Identity());
  world.ResetJointState(id, {0.03});
  const double I = icom + m * d * d;  // about the hinge (x axis, ixx = icom)
  const double expected = 2.0 * M_PI * std::sqrt(I / (m * g * d));
  const double measured = MeasurePeriod(world, id, 10000);
  EXPECT_NEAR(measured / expected, 1.0, 0.005) << "measured " << measured << " s, expected " << expected << " s";
}

TEST(WorldTest, MultibodyLinkVelocitiesFollowTheJointRate) {
  const double d = 0.25;
  World world;
  const int id = world.AddModel(LoadUrdfString(PendulumUrdf(0.8, d, 0.004, "0 0 0", "1 0 0"), "p.urdf"),
                                Eigen::Isometry3d::Identity());
  world.ResetJointState(id, {0.4});
  for (int i = 0; i < 200; ++i) world.Step();
  const double qd = world.JointVelocities(id)[0];
  ASSERT_GT(std::abs(qd), 0.1);
  EXPECT_EQ(world.JointVelocity(id, 0), qd);
  EXPECT_EQ(world.JointPosition(id, 0), world.JointPositions(id)[0]);
  EXPECT_THROW(static_cast<void>(world.JointPosition(id, 1)), std::out_of_range);
  const Eigen::Vector3d w = world.LinkAngularVelocity(id, 1);
  EXPECT_TRUE(w.isApprox(Eigen::Vector3d(qd, 0, 0), 1e-9)) << w.transpose();
  // the COM moves on a circle about the hinge (0, 0, 1): v = w x r
  const Eigen::Vector3d r = world.LinkGroupCom(id, 1) - Eigen::Vector3d(0, 0, 1);
  EXPECT_NEAR(r.norm(), d, 1e-9);
  EXPECT_TRUE(world.LinkComLinearVelocity(id, 1).isApprox(w.cross(r), 1e-9))
      << world.LinkComLinearVelocity(id, 1).transpose() << " vs " << w.cross(r).transpose();
}

TEST(WorldTest, PendulumUsesTheRotatedInertiaFromTheFile) {
  // inertial frame turned 90 deg about z: the hinge (x) then sees iyy of the file
  const double m = 0.5, d = 0.1, icom = 0.01, g = 9.81;
  World world;
  const int id = world.AddModel(
      LoadUrdfString(PendulumUrdf(m, d, icom, "0 0 " + Num(M_PI / 2), "1 0 0"), "p.urdf"),
      Eigen::Isometry3d::Identity());
  world.ResetJointState(id, {0.03});
  const double I = 1.5 * icom + m * d * d;
  const double expected = 2.0 * M_PI * std::sqrt(I / (m * g * d));
  EXPECT_NEAR(MeasurePeriod(world, id, 10000) / expected, 1.0, 0.005);
}

std::vector<double> Trajectory() {
  World world;
  world.AddGroundPlane(0.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.3);
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const std::string box =
      "<robot name=\"box\"><link name=\"box\">" + Inertial(0.3, "0 0 0", 1e-4, 2e-4, 3e-4) +
      "<collision><geometry><box size=\"0.05 0.08 0.03\"/></geometry></collision></link></robot>";
  const int a = world.AddModel(LoadUrdfString(box, "box.urdf"), X);
  const int p = world.AddModel(LoadUrdfString(PendulumUrdf(0.8, 0.25, 0.004, "0 0 0", "1 0 0"), "p.urdf"),
                               Eigen::Isometry3d::Identity());
  world.ResetJointState(p, {1.0});
  std::vector<double> out;
  for (int i = 0; i < 1500; ++i) {
    world.Step();
    const Eigen::Isometry3d Xa = world.LinkPose(a, 0);
    out.insert(out.end(), Xa.data(), Xa.data() + 16);
    out.push_back(world.JointPositions(p)[0]);
  }
  return out;
}

TEST(WorldTest, TwoRunsGiveBitIdenticalTrajectories) {
  const std::vector<double> first = Trajectory();
  const std::vector<double> second = Trajectory();
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << "at " << i;
}

TEST(WorldTest, BoxComesToRestOnTheGround) {
  World world;
  world.AddGroundPlane(0.0);
  const std::string box =
      "<robot name=\"box\"><link name=\"box\">" + Inertial(0.3, "0 0 0", 1e-4, 2e-4, 3e-4) +
      "<collision><geometry><box size=\"0.05 0.08 0.03\"/></geometry></collision></link></robot>";
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.1);
  const int id = world.AddModel(LoadUrdfString(box, "box.urdf"), X);
  for (int i = 0; i < 2000; ++i) world.Step();
  EXPECT_NEAR(world.LinkPose(id, 0).translation().z(), 0.015, 2e-4);
  // the ground carries the weight: normal forces sum to m g
  double normal = 0.0;
  for (const ContactPoint& c : world.Contacts(id, -1)) normal += c.normal_force;
  EXPECT_NEAR(normal, 0.3 * 9.81, 0.03);
}

TEST(WorldTest, ForEachContactVisitsThePointsContactsReturnsInTheSameOrder) {
  World world;
  world.AddGroundPlane(0.0);
  const std::string box =
      "<robot name=\"box\"><link name=\"box\">" + Inertial(0.3, "0 0 0", 1e-4, 2e-4, 3e-4) +
      "<collision><geometry><box size=\"0.05 0.08 0.03\"/></geometry></collision></link></robot>";
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 0.1);
  const int id = world.AddModel(LoadUrdfString(box, "box.urdf"), X);
  for (int i = 0; i < 500; ++i) world.Step();
  const std::vector<ContactPoint> listed = world.Contacts(id, -1);
  ASSERT_GE(listed.size(), 3u);
  size_t n = 0;
  world.ForEachContact(id, -1, [&](const ContactPoint& c) {
    ASSERT_LT(n, listed.size());
    EXPECT_EQ(c.link_a, listed[n].link_a);
    EXPECT_EQ(c.p_W_on_a, listed[n].p_W_on_a);
    EXPECT_EQ(c.normal_force, listed[n].normal_force);
    EXPECT_EQ(c.friction_force_W, listed[n].friction_force_W);
    ++n;
  });
  EXPECT_EQ(n, listed.size());
  // the other way round: the same points seen from the ground (normal and friction reversed)
  n = 0;
  world.ForEachContact(-1, id, [&](const ContactPoint& c) {
    ASSERT_LT(n, listed.size());
    EXPECT_EQ(c.body_a, -1);
    EXPECT_EQ(c.normal_W, Eigen::Vector3d(-listed[n].normal_W));
    ++n;
  });
  EXPECT_EQ(n, listed.size());
}

TEST(WorldTest, RunawayVelocityMarksTheWorldFailedInsteadOfCrashing) {
  WorldConfig config;
  config.max_linear_speed = 5.0;
  World world(config);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, 100);
  world.AddModel(LoadUrdfString(testing::SphereUrdf(0.2, 0.02), "ball.urdf"), X);
  StepStatus status = StepStatus::kOk;
  int steps = 0;
  while (status == StepStatus::kOk && steps < 2000) {
    status = world.Step();
    ++steps;
  }
  EXPECT_EQ(status, StepStatus::kFailed);
  EXPECT_TRUE(world.failed());
  EXPECT_NE(world.failure().find("runaway linear speed"), std::string::npos) << world.failure();
  // 5 m/s at 9.81 m/s^2 is reached after 510 steps
  EXPECT_EQ(steps, 510);
  const double t = world.time();
  EXPECT_EQ(world.Step(), StepStatus::kFailed);
  EXPECT_EQ(world.time(), t);
}

TEST(WorldTest, RejectsABadConfiguration) {
  WorldConfig config;
  config.dt = 0.0;
  EXPECT_THROW(World bad(config), ConfigError);
  for (double residual : {-1e-12, 1e-3, std::nan("")}) {
    WorldConfig c;
    c.residual_threshold = residual;
    EXPECT_THROW(World bad(c), ConfigError) << residual;
  }
}

}  // namespace
}  // namespace slip

namespace slip {
namespace {

TEST(WorldTest, MimicJointFollowsItsLeaderAndServoTracksTheTarget) {
  WorldConfig config;
  config.gravity = Eigen::Vector3d::Zero();
  World world(config);
  const std::string xml =
      "<robot name=\"g\"><link name=\"base\"/>"
      "<joint name=\"left\" type=\"prismatic\"><parent link=\"base\"/><child link=\"l\"/><axis xyz=\"0 1 0\"/>"
      "<limit lower=\"0\" upper=\"0.04\" effort=\"50\" velocity=\"0.1\"/></joint>"
      "<link name=\"l\">" + testing::Inertial(0.05, "0 0 0", 1e-5, 1e-5, 1e-5) + "</link>"
      "<joint name=\"right\" type=\"prismatic\"><parent link=\"base\"/><child link=\"r\"/><axis xyz=\"0 -1 0\"/>"
      "<limit lower=\"0\" upper=\"0.08\" effort=\"50\" velocity=\"0.1\"/><mimic joint=\"left\" multiplier=\"2\"/></joint>"
      "<link name=\"r\">" + testing::Inertial(0.05, "0 0 0", 1e-5, 1e-5, 1e-5) + "</link></robot>";
  const int id = world.AddModel(LoadUrdfString(xml, "g.urdf"), Eigen::Isometry3d::Identity());
  JointServoCommand c;
  c.position = 0.03;
  c.max_effort = 50.0;
  world.SetJointServo(id, 0, c);
  for (int i = 0; i < 500; ++i) ASSERT_EQ(world.Step(), StepStatus::kOk);
  const auto q = world.JointPositions(id);
  EXPECT_NEAR(q[0], 0.03, 1e-5);
  EXPECT_NEAR(q[1], 0.06, 1e-4);
}

// the taxel rays see a collision shape's own surface, margin included: a box's faces where its URDF size
// puts them, a mesh hull's where its mesh is
TEST(WorldTest, RaysHitABoxAtItsFaces) {
  World world;
  const std::string xml = "<robot name=\"box\"><link name=\"box\">" +
                          Inertial(1.0, "0 0 0", 1e-3, 1e-3, 1e-3) +
                          "<collision><geometry><box size=\"0.04 0.03 0.11\"/></geometry></collision></link></robot>";
  const int box = world.AddModel(LoadUrdfString(xml, "box.urdf"), Eigen::Isometry3d::Identity(), true);
  const Eigen::Vector3d from[2] = {{0.1, 0.003, 0.01}, {0.1, 0.0, 0.0}};
  double hit[2] = {0.0, 0.0};
  world.RayDistances(box, from, 2, -Eigen::Vector3d::UnitX(), 0.2, hit);
  EXPECT_NEAR(hit[0], 0.08, 1e-12);
  EXPECT_NEAR(hit[1], 0.08, 1e-12);
  const Eigen::Vector3d above(0.0, 0.0, 0.1);
  world.RayDistances(box, &above, 1, -Eigen::Vector3d::UnitZ(), 0.2, hit);
  EXPECT_NEAR(hit[0], 0.1 - 0.055, 1e-12);
}

}  // namespace
}  // namespace slip

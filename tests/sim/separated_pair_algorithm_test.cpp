// Skipping the narrowphase of pairs a distance bound proves apart changes nothing: the same run bit
// for bit with and without it (WorldConfig::skip_separated_pairs), and it does skip.

#include <gtest/gtest.h>

#include <vector>

#include "engine/sim/slip_rig.h"
#include "engine/sim/tool_rotation_drive.h"
#include "engine/sim/urdf_loader.h"
#include "engine/sim/world.h"
#include "tests/support/inline_urdf.h"
#include "tests/support/rig_free_slip.h"

namespace slip {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string CylinderUrdf(const std::string& name, double mass, double radius, double length) {
  return "<robot name=\"" + name + "\"><link name=\"" + name + "\">" +
         testing::Inertial(mass, "0 0 0", 1e-4, 1e-4, 1e-4) + "<collision><geometry><cylinder radius=\"" +
         testing::Num(radius) + "\" length=\"" + testing::Num(length) + "\"/></geometry></collision></link></robot>";
}

struct DropRun {
  std::vector<double> trajectory;  // the falling cylinder's pose, every step
  std::vector<int> contacts;       // its contact points with the pillar, every step
  int64_t skipped = 0;
};

// a tipped puck falls beside a fixed pillar, their world AABBs overlapping from the start 9.5 mm
// apart; gravity, tilted towards the pillar, brings it against the pillar, down which it slides and
// tumbles onto the ground
DropRun Drop(bool skip) {
  WorldConfig config;
  config.skip_separated_pairs = skip;
  config.gravity = Eigen::Vector3d(-1.5, -1.5, -9.5);
  World world(config);
  world.AddGroundPlane(0.0);
  Eigen::Isometry3d X_pillar = Eigen::Isometry3d::Identity();
  X_pillar.translation() = Eigen::Vector3d(0.0, 0.0, 0.15);
  const int pillar =
      world.AddModel(LoadUrdfString(CylinderUrdf("pillar", 1.0, 0.02, 0.3), "pillar.urdf"), X_pillar, true);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.035, 0.035, 0.15);
  X.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, -1, 0).normalized()).toRotationMatrix();
  const int puck = world.AddModel(LoadUrdfString(CylinderUrdf("puck", 0.1, 0.02, 0.01), "puck.urdf"), X);
  DropRun run;
  for (int i = 0; i < 600; ++i) {
    EXPECT_EQ(world.Step(), StepStatus::kOk);
    const Eigen::Isometry3d X_W = world.LinkPose(puck, 0);
    for (int r = 0; r < 3; ++r) {
      run.trajectory.push_back(X_W.translation()[r]);
      for (int c = 0; c < 3; ++c) run.trajectory.push_back(X_W.linear()(r, c));
    }
    run.contacts.push_back(static_cast<int>(world.Contacts(puck, pillar).size()));
  }
  run.skipped = world.skipped_pair_checks();
  return run;
}

TEST(SeparatedPairAlgorithmTest, AFallingPuckMeetsThePillarOnTheSameStepBitForBit) {
  const DropRun bullet = Drop(false);
  const DropRun skipping = Drop(true);
  EXPECT_EQ(bullet.skipped, 0);
  int first_contact = -1, steps_in_contact = 0;
  for (size_t i = 0; i < bullet.contacts.size(); ++i) {
    if (bullet.contacts[i] > 0 && first_contact < 0) first_contact = static_cast<int>(i);
    steps_in_contact += bullet.contacts[i] > 0;
  }
  // about 95 steps to close the gap: most of them skipped; then it slides along the pillar
  ASSERT_GT(first_contact, 50);
  EXPECT_GT(steps_in_contact, 20);
  EXPECT_GT(skipping.skipped, first_contact / 2);
  EXPECT_EQ(skipping.contacts, bullet.contacts);
  ASSERT_EQ(skipping.trajectory.size(), bullet.trajectory.size());
  for (size_t i = 0; i < bullet.trajectory.size(); ++i) ASSERT_EQ(skipping.trajectory[i], bullet.trajectory[i]) << i;
}

struct RigRun {
  std::vector<double> record;  // truth angle and pad forces every step, tactile frames as they come
  double final_angle = 0.0;    // [rad]
  int64_t skipped = 0;
};

// the paper's procedure on Training B at 5 units (its calibrated opening), then a free slip of 2 s
RigRun SlipOnce(bool skip) {
  SlipRigConfig config;
  config.object_urdf = ResolveObjectUrdf("train_b");
  config.world.skip_separated_pairs = skip;
  SlipRig rig(config);
  ToolRotationDrive drive(rig);
  testing::StartFreeSlip(rig, drive, 5);
  RigRun run;
  for (int i = 0; i < 2000; ++i) {
    EXPECT_EQ(drive.Step(), StepStatus::kOk);
    const SlipRigTruth& t = rig.truth();
    run.record.insert(run.record.end(), {t.angle, t.normal_force[0], t.normal_force[1], t.tangential_force[0]});
    if (rig.tactile().FrameReady())
      for (uint16_t v : rig.tactile().frame().s) run.record.push_back(v);
  }
  run.final_angle = rig.truth().angle;
  run.skipped = rig.world().skipped_pair_checks();
  return run;
}

TEST(SeparatedPairAlgorithmTest, TheSlipRigRunsTheSameBitForBitAndSkipsTheFingersNearTheObject) {
  const RigRun bullet = SlipOnce(false);
  const RigRun skipping = SlipOnce(true);
  EXPECT_EQ(bullet.skipped, 0);
  // the finger links and the palm near the object: several pairs skipped on most of the 2900 steps
  EXPECT_GT(skipping.skipped, 2900);
  ASSERT_EQ(skipping.record.size(), bullet.record.size());
  for (size_t i = 0; i < bullet.record.size(); ++i) ASSERT_EQ(skipping.record[i], bullet.record[i]) << i;
  // and the object did turn in that time
  EXPECT_GT(bullet.final_angle, 20.0 * kDeg);
}

}  // namespace
}  // namespace slip
